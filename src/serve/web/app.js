// limner serve: the page's logic. It keeps the scene document in memory, edits it
// from the parameter panel and the mouse, POSTs it to /api/scene and shows the
// progressive preview levels of each accepted generation (contract: the server's
// /api/scene, /api/preview and /api/save endpoints).

const $ = (selector) => document.querySelector(selector);

// ---------------------------------------------------------------- JSON pointers
function parsePointer(pointer) {
  if (pointer === '') return [];
  return pointer.slice(1).split('/').map((t) => t.replace(/~1/g, '/').replace(/~0/g, '~'));
}

function getAt(root, pointer) {
  let node = root;
  for (const token of parsePointer(pointer)) {
    if (node === null || typeof node !== 'object' || !(token in node)) return undefined;
    node = node[token];
  }
  return node;
}

const isIndex = (token) => /^\d+$/.test(token);

// Creates missing parents: an array where the next token is an index (the
// scene's lists: lights, objects, layers), else an object (optional groups).
function setAt(root, pointer, value) {
  const tokens = parsePointer(pointer);
  let node = root;
  tokens.slice(0, -1).forEach((token, i) => {
    if (node[token] === null || typeof node[token] !== 'object') node[token] = isIndex(tokens[i + 1]) ? [] : {};
    node = node[token];
  });
  node[tokens.at(-1)] = value;
}

function removeAt(root, pointer) {
  const tokens = parsePointer(pointer);
  let node = root;
  for (const token of tokens.slice(0, -1)) {
    if (node === null || typeof node !== 'object') return;
    node = node[token];
  }
  if (node && typeof node === 'object' && !Array.isArray(node)) delete node[tokens.at(-1)];
}

// The dotted path errors name (JsonDocument::display_path): styles.wc.layers[0].k_specular.
function displayPath(pointer) {
  let path = '';
  for (const token of parsePointer(pointer)) path += isIndex(token) ? `[${token}]` : (path ? '.' : '') + token;
  return path;
}

function deepEqual(a, b) {
  if (a === b) return true;
  if (typeof a !== 'object' || typeof b !== 'object' || a === null || b === null) return false;
  if (Array.isArray(a) !== Array.isArray(b)) return false;
  const ka = Object.keys(a), kb = Object.keys(b);
  return ka.length === kb.length && ka.every((k) => deepEqual(a[k], b[k]));
}

function element(tag, attributes = {}, ...children) {
  const node = document.createElement(tag);
  for (const [k, v] of Object.entries(attributes)) {
    if (v === undefined || v === null || v === false) continue;
    if (k === 'class') node.className = v;
    else if (k === 'text') node.textContent = v;
    else if (k.startsWith('on')) node.addEventListener(k.slice(2), v);
    else node.setAttribute(k, v === true ? '' : String(v));
  }
  for (const child of children) if (child !== null && child !== undefined) node.append(child);
  return node;
}

// ---------------------------------------------------------------- state
let scene = null;       // the last accepted server state (GET/POST /api/scene)
let doc = null;         // the document being edited (may be ahead of `scene`)
let structure = '';     // signature of the panel's layout, to rebuild only when it changes
let currentView = 'color';
let moving = false;     // the camera is being dragged or wheeled: only low levels matter
let breakdownOpen = false;
const openGroups = new Map();  // group pointer → open, remembered across rebuilds
const rows = new Map();        // entry path → {row, update}

const img = $('#preview');

// ---------------------------------------------------------------- errors and status
function showError(body, status) {
  const bar = $('#error');
  const message = body && body.error ? body.error : `HTTP ${status}`;
  bar.replaceChildren(element('strong', { text: message }));
  if (body && body.location) bar.append(element('span', { class: 'location', text: body.location }));
  bar.hidden = false;
  for (const r of document.querySelectorAll('.invalid')) r.classList.remove('invalid');
  const row = body && typeof body.location === 'string' ? rowOfLocation(body.location) : null;
  if (row) row.classList.add('invalid');
}

// A location ends with the value's dotted path in parentheses, "file:line:col (json.path)"
// (preview_server.cpp's location_text); the file label may hold parentheses and a key may
// hold dots, so the rows' own paths are matched against its end rather than parsed out of
// it. A path below every row (inside a paint) marks the nearest row or section above it.
function rowOfLocation(location) {
  if (!location.endsWith(')')) return null;
  // A row, else the section of an object without a row of its own (a layer missing its kind).
  const byPath = new Map();
  for (const details of document.querySelectorAll('#params details[data-group]')) {
    if (details.dataset.group) byPath.set(displayPath(details.dataset.group), details);
  }
  for (const [pointer, entry] of rows) byPath.set(displayPath(pointer), entry.row);
  for (let open = location.indexOf(' ('); open !== -1; open = location.indexOf(' (', open + 1)) {
    for (let path = location.slice(open + 2, -1); path; path = path.replace(/(\.[^.[]*|\[\d+\])$/, '')) {
      if (byPath.has(path)) return byPath.get(path);
      if (!/(\.[^.[]*|\[\d+\])$/.test(path)) break;
    }
  }
  return null;
}

function clearError() {
  $('#error').hidden = true;
  for (const r of document.querySelectorAll('.invalid')) r.classList.remove('invalid');
}

function setRefining(on) { $('#refining').hidden = !on; }

// ---------------------------------------------------------------- sending the document
// At most one POST in flight; edits made meanwhile are sent, newest only, when it returns.
// `since` holds the changes made after the document in flight was sent: the server's
// answer is that document as it stored it (with the default watercolor layers written
// out), and the page takes it as its own with those changes made again on top.
const sender = { timer: null, inFlight: false, dirty: false, refused: false, waiters: [], since: [] };

// Every change to the document goes through here.
function change(pointer, value) {
  if (value === undefined) removeAt(doc, pointer);
  else setAt(doc, pointer, value);
  sender.since.push({ pointer, value: value === undefined ? undefined : structuredClone(value) });
}

function adopt(stored) {
  doc = structuredClone(stored);
  for (const { pointer, value } of sender.since) {
    if (value === undefined) removeAt(doc, pointer);
    else setAt(doc, pointer, structuredClone(value));
  }
}

function scheduleSend() {
  sender.dirty = true;
  // A throttle rather than a trailing debounce: a long drag still previews as it goes.
  if (!sender.timer && !sender.inFlight) sender.timer = setTimeout(flush, 30);
}

async function flush() {
  sender.timer = null;
  if (sender.inFlight || !sender.dirty) return;
  sender.dirty = false;
  sender.inFlight = true;
  sender.since = [];
  try {
    const response = await fetch('/api/scene', {
      method: 'POST', headers: { 'content-type': 'application/json' }, body: JSON.stringify({ document: doc }),
    });
    const body = await response.json().catch(() => null);
    if (response.ok && body) {
      sender.refused = false;
      clearError();
      adopt(body.document);
      accept(body);
    } else {
      sender.refused = true;
      showError(body, response.status);
    }
  } catch (error) {
    sender.refused = true;
    showError({ error: `server unreachable: ${error.message}` });
  } finally {
    sender.inFlight = false;
    if (sender.dirty) flush();
    else for (const resolve of sender.waiters.splice(0)) resolve();
  }
}

function settled() {
  if (!sender.timer && !sender.inFlight && !sender.dirty) return Promise.resolve();
  return new Promise((resolve) => sender.waiters.push(resolve));
}

function edit(pointer, value) {
  change(pointer, value);
  rows.get(pointer)?.update();
  refreshLabels();
  scheduleSend();
}

// A choice that decides which keys its object may hold (a style's look, a light's type,
// a layer's kind): set, or reset (`value` undefined) to another kind, the object keeps only
// the keys every choice accepts, in their order, or the old kind's keys would be refused
// as unknown. The new kind's panels follow with the server's answer.
function switchKind(entry, value) {
  const block = getAt(doc, entry.group);
  const isObject = block !== null && typeof block === 'object' && !Array.isArray(block);
  if (!isObject || deepEqual(block[entry.key] ?? entry.default, value ?? entry.default)) {
    edit(entry.path, value);
    return;
  }
  const kept = {};
  for (const [key, old] of Object.entries(block)) {
    if (key === entry.key) { if (value !== undefined) kept[key] = value; }
    else if (entry.common_keys.includes(key)) kept[key] = old;
  }
  if (value !== undefined) kept[entry.key] = value;
  edit(entry.group, kept);
  for (const [pointer, { update }] of rows) if (pointer.startsWith(`${entry.group}/`)) update();
}

// Setting or resetting a key; a kind switch takes its object's stale keys with it.
function editEntry(entry, value) {
  if (entry.switches_kind) switchKind(entry, value);
  else edit(entry.path, value);
}

// ---------------------------------------------------------------- accepting a state
function accept(state) {
  const first = scene === null;
  scene = state;
  if (first) doc = structuredClone(state.document);
  $('#source').textContent = state.source;
  if (first) $('#save-path').value = state.save_path || 'tuned.json';
  const signature = JSON.stringify([
    state.schema.map((e) => [e.path, e.group, e.type, e.default, e.choices, e.slider_min, e.slider_max, e.step, e.min, e.max,
      e.common_keys, e.animation_tracks]),
    state.paints.map((p) => [p.name, p.over_white, p.over_black]),
  ]);
  if (signature !== structure) {
    structure = signature;
    buildPanel();
  } else {
    refreshValues();
  }
  buildViews();
  if (breakdownOpen) buildBreakdown();
  preview.abortOlder(state.generation);
  pump();
}

// ---------------------------------------------------------------- the panel
const TOP_LABELS = { '': 'Scene', render: 'Render', camera: 'Camera', lights: 'Lights', objects: 'Objects',
  styles: 'Styles', paints: 'Paints', animation: 'Animation' };
const ITEM_NAMES = { lights: 'light', objects: 'object', layers: 'layer', paints: 'paint' };

function paintLabel(paint) {
  if (typeof paint === 'string') return paint;
  return paint ? 'custom paint' : '';
}

// Names where the document has them: an object's "name", a layer's kind and paint, a light's type.
function groupLabel(pointer) {
  const tokens = parsePointer(pointer);
  if (tokens.length === 0) return TOP_LABELS[''];
  const last = tokens.at(-1);
  if (tokens.length === 1) return TOP_LABELS[last] ?? last;
  const value = doc ? getAt(doc, pointer) : undefined;
  const parentKey = tokens.at(-2);
  if (/^\d+$/.test(last) && Array.isArray(getAt(doc, pointer.slice(0, pointer.lastIndexOf('/'))))) {
    if (value && typeof value.name === 'string' && value.name) return value.name;
    let label = `${ITEM_NAMES[parentKey] ?? parentKey} ${last}`;
    if (value && parentKey === 'layers' && value.kind) {
      label += ` — ${value.kind}` + (value.paint ? ` (${paintLabel(value.paint)})` : '');
    } else if (value && value.type) {
      label += ` — ${value.type}`;
    }
    return label;
  }
  if (parentKey === 'styles' && value && value.look) return `${last} (${value.look})`;
  return last;
}

function defaultOpen(pointer) {
  const depth = parsePointer(pointer).length;
  return depth <= 1 || /^\/styles\/[^/]+(\/layers(\/\d+)?)?$/.test(pointer);
}

function isOpen(pointer) {
  return openGroups.has(pointer) ? openGroups.get(pointer) : defaultOpen(pointer);
}

function groupTree(schema) {
  const nodes = new Map();
  const ensure = (pointer) => {
    if (nodes.has(pointer)) return nodes.get(pointer);
    const node = { pointer, entries: [], children: [] };
    nodes.set(pointer, node);
    if (pointer !== '') ensure(pointer.slice(0, pointer.lastIndexOf('/'))).children.push(node);
    return node;
  };
  const root = ensure('');
  for (const entry of schema) ensure(entry.group).entries.push(entry);
  // An optional object with keys of its own is switched on and off in its section's header.
  for (const entry of schema) {
    if (entry.type !== 'object' || !nodes.has(entry.path)) continue;
    nodes.get(entry.path).object = entry;
    const parent = nodes.get(entry.group);
    parent.entries = parent.entries.filter((e) => e !== entry);
  }
  return root;
}

function buildPanel() {
  const panel = $('#panel');
  const scroll = panel.scrollTop;
  const active = document.activeElement;
  const focus = active && active.dataset && active.dataset.path !== undefined
    ? { path: active.dataset.path, part: active.dataset.part } : null;

  rows.clear();
  const root = groupTree(scene.schema);
  const sections = [];
  // The scene's top-level keys in the order of the scene format, others after them as read.
  const order = ['/render', '/camera', '/lights', '/objects', '/styles', '/paints'];
  const rank = (node) => (order.includes(node.pointer) ? order.indexOf(node.pointer) : order.length);
  for (const child of [...root.children].sort((a, b) => rank(a) - rank(b))) sections.push(section(child, 0));
  if (root.entries.length) sections.push(section({ pointer: '', entries: root.entries, children: [] }, 0));
  $('#params').replaceChildren(...sections);

  if (focus) {
    const selector = `[data-path="${CSS.escape(focus.path)}"]` + (focus.part ? `[data-part="${CSS.escape(focus.part)}"]` : '');
    const again = document.querySelector(selector);
    if (again) again.focus({ preventScroll: true });
  }
  panel.scrollTop = scroll;
}

function section(node, depth) {
  const details = element('details', { class: `group depth-${Math.min(depth, 4)}`, 'data-group': node.pointer });
  details.open = isOpen(node.pointer);
  details.addEventListener('toggle', () => openGroups.set(node.pointer, details.open));
  const summary = element('summary', {}, element('span', { class: 'group-label', text: groupLabel(node.pointer) }));
  if (node.object) summary.append(objectToggle(node.object, details));
  details.append(summary);
  const body = element('div', { class: 'group-body' });
  for (const entry of node.entries) body.append(entryRow(entry));
  for (const child of node.children) body.append(section(child, depth + 1));
  details.append(body);
  return details;
}

// The header switch of an optional object: on adds {}, off removes the key (its default).
function objectToggle(entry, details) {
  const box = element('input', { type: 'checkbox', class: 'enable', 'data-path': entry.path,
    'aria-label': `${entry.key} enabled`, title: `${entry.description} (on: add it; off: remove it, the default)` });
  // A click on the switch toggles the value, not the section.
  box.addEventListener('click', (event) => event.stopPropagation());
  box.addEventListener('change', () => {
    if (box.checked) { openGroups.set(entry.path, true); details.open = true; }
    edit(entry.path, box.checked ? {} : undefined);
  });
  const update = () => {
    const present = getAt(doc, entry.path);
    box.checked = present !== undefined && present !== null && typeof present === 'object';
    details.classList.toggle('absent', !box.checked);
    details.classList.toggle('present', present !== undefined);
  };
  rows.set(entry.path, { row: details, update });
  update();
  return element('span', { class: 'switch', title: entry.description }, box, element('span', { class: 'small', text: 'on' }));
}

function refreshLabels() {
  for (const details of document.querySelectorAll('#params details[data-group]')) {
    const label = details.querySelector(':scope > summary > .group-label');
    const text = groupLabel(details.dataset.group);
    if (label.textContent !== text) label.textContent = text;
  }
}

function refreshValues() {
  for (const { update } of rows.values()) update();
  refreshLabels();
}

function entryRow(entry) {
  const row = element('div', { class: `entry type-${entry.type}`, 'data-entry': entry.path });
  const mark = element('span', { class: 'mark', title: 'differs from the default', 'aria-hidden': 'true' });
  const label = element('label', { class: 'key', title: entry.description }, mark, entry.key);
  const control = makeControl(entry);
  // A required key (a layer's kind, an object's mesh) has no default to go back to.
  const required = entry.default === null || entry.default === undefined;
  const reset = element('button', {
    type: 'button', class: 'reset', 'data-reset': entry.path,
    title: required ? 'required: there is no default to reset to'
                    : `reset to the default (${JSON.stringify(entry.default)}): removes the key` +
                      (entry.switches_kind ? ', and the keys that not every kind accepts' : ''),
    text: '↺', onclick: () => editEntry(entry, undefined),
  });
  reset.disabled = required;
  const description = element('div', { class: 'desc', text: entry.description });
  const line = element('div', { class: 'line' }, label, control.element, reset);
  if (entry.animated) {
    row.classList.add('animated');
    line.insertBefore(element('span', { class: 'badge animated', title: animationNote(entry, true), text: 'animated' }), reset);
    description.append(element('span', { class: 'animated-note', text: ` ${animationNote(entry, false)}` }));
  }
  row.append(line, description);

  // The mark, and the control's value unless the user is typing or dragging in it.
  const update = () => {
    const present = getAt(doc, entry.path);
    row.classList.toggle('changed', !required && present !== undefined && !deepEqual(present, entry.default));
    row.classList.toggle('present', present !== undefined);
    const active = document.activeElement;
    if (row.contains(active) && active.matches('input[type=range], input[type=text], input[type=number]')) return;
    control.set(present === undefined ? entry.default : present, present !== undefined);
  };
  rows.set(entry.path, { row, update });
  update();
  return row;
}

// What a track does to a key: the preview shows the animation's first frame, and the
// track writes its value there over the document's. `long`: the tooltip's words.
function animationNote(entry, long) {
  const frames = doc && doc.animation && Array.isArray(doc.animation.frames) ? doc.animation.frames : null;
  const frame = frames && Number.isFinite(frames[0]) ? `frame ${frames[0]}` : 'the first frame';
  const tracks = (entry.animation_tracks ?? []).map((t) => {
    const path = doc?.animation?.tracks?.[t]?.path;
    return `track ${t}` + (typeof path === 'string' ? ` (${path})` : '');
  }).join(' and ') || 'a track';
  if (!long) return `Animated: ${tracks} sets it at ${frame}, the frame shown.`;
  return `Driven by the animation: ${tracks} sets this value at ${frame}, the frame the preview shows, so an ` +
    'edit here changes only what the track does not set. Edit the track\'s keys (animation.tracks) to change it.';
}

function makeControl(entry) {
  switch (entry.type) {
    case 'number': case 'integer': return numberControl(entry);
    case 'boolean': return booleanControl(entry);
    case 'choice': return choiceControl(entry);
    case 'color': return colorControl(entry);
    case 'vec2': case 'vec3': return vectorControl(entry, entry.type === 'vec3' ? 3 : 2);
    case 'paint': return paintControl(entry);
    case 'object': return objectControl(entry);
    case 'json': return textControl(entry, true);
    default: return textControl(entry, false);
  }
}

function numberControl(entry) {
  const integer = entry.type === 'integer';
  const step = entry.step ?? (integer ? 1 : 0.01);
  const lo = entry.slider_min ?? entry.min ?? 0, hi = entry.slider_max ?? entry.max ?? 1;
  const slider = element('input', { type: 'range', min: lo, max: hi, step, 'data-path': entry.path, 'data-part': 'slider',
    'aria-label': entry.key });
  const box = element('input', { type: 'number', step, min: entry.min, max: entry.max, 'data-path': entry.path,
    'data-part': 'number', 'aria-label': `${entry.key} value` });
  const parse = (text) => {
    const v = Number(text);
    if (text === '' || !Number.isFinite(v)) return undefined;
    return integer ? Math.round(v) : v;
  };
  slider.addEventListener('input', () => {
    const v = parse(slider.value);
    box.value = String(v);
    edit(entry.path, v);
  });
  box.addEventListener('input', () => {
    const v = parse(box.value);
    box.classList.toggle('bad', v === undefined);
    if (v === undefined) return;
    slider.value = String(v);
    edit(entry.path, v);
  });
  return {
    element: element('span', { class: 'control number' }, slider, box),
    set(value) {
      // A value derived from others (its default is described, not a number) reads "auto".
      slider.classList.toggle('derived', typeof value !== 'number');
      if (typeof value !== 'number') { box.value = ''; box.placeholder = 'auto'; return; }
      slider.value = String(value);
      box.value = String(value);
      box.classList.remove('bad');
    },
  };
}

function booleanControl(entry) {
  const box = element('input', { type: 'checkbox', 'data-path': entry.path, 'aria-label': entry.key });
  box.addEventListener('change', () => edit(entry.path, box.checked));
  return { element: element('span', { class: 'control' }, box), set(value) { box.checked = value === true; } };
}

function choiceControl(entry) {
  const select = element('select', { 'data-path': entry.path, 'aria-label': entry.key });
  const choices = entry.choices ?? [];
  for (const c of choices) select.append(element('option', { value: c, text: c }));
  select.addEventListener('change', () => editEntry(entry, select.value));
  return {
    element: element('span', { class: 'control' }, select),
    set(value) {
      if (typeof value === 'string' && !choices.includes(value) && !select.querySelector(`option[value="${CSS.escape(value)}"]`)) {
        select.append(element('option', { value, text: value }));
      }
      select.value = value ?? '';
    },
  };
}

function normaliseHex(value) {
  if (typeof value !== 'string') return null;
  const short = /^#([0-9a-f])([0-9a-f])([0-9a-f])$/i.exec(value);
  if (short) return `#${short[1]}${short[1]}${short[2]}${short[2]}${short[3]}${short[3]}`.toLowerCase();
  return /^#[0-9a-f]{6}$/i.test(value) ? value.toLowerCase() : null;
}

function colorControl(entry) {
  const picker = element('input', { type: 'color', 'data-path': entry.path, 'data-part': 'picker', 'aria-label': entry.key });
  const text = element('input', { type: 'text', class: 'hex', spellcheck: 'false', 'data-path': entry.path, 'data-part': 'text',
    'aria-label': `${entry.key} as #rrggbb` });
  picker.addEventListener('input', () => { text.value = picker.value; edit(entry.path, picker.value); });
  text.addEventListener('change', () => {
    const hex = normaliseHex(text.value.trim());
    text.classList.toggle('bad', hex === null);
    if (hex !== null) { picker.value = hex; edit(entry.path, hex); }
  });
  return {
    element: element('span', { class: 'control color' }, picker, text),
    set(value) {
      const hex = normaliseHex(value);
      if (hex) picker.value = hex;
      // Absent with a derived default (the background is the paper's colour): "auto", no swatch.
      const derived = value === null || value === undefined;
      picker.classList.toggle('derived', derived);
      text.placeholder = derived ? 'auto' : '';
      text.value = derived ? '' : typeof value === 'string' ? value : JSON.stringify(value);
      text.classList.remove('bad');
    },
  };
}

function vectorControl(entry, size) {
  const boxes = [];
  const names = ['x', 'y', 'z'];
  for (let i = 0; i < size; i++) {
    boxes.push(element('input', { type: 'number', step: entry.step ?? 0.01, 'data-path': entry.path, 'data-part': String(i),
      'aria-label': `${entry.key} ${names[i]}`, title: names[i] }));
  }
  const read = () => boxes.map((b) => Number(b.value));
  for (const box of boxes) {
    box.addEventListener('input', () => {
      const v = read();
      const ok = boxes.every((b) => b.value !== '') && v.every(Number.isFinite);
      box.classList.toggle('bad', !ok);
      if (ok) edit(entry.path, v);
    });
  }
  return {
    element: element('span', { class: 'control vector' }, ...boxes),
    set(value) {
      if (!Array.isArray(value)) return;
      boxes.forEach((b, i) => { if (document.activeElement !== b) b.value = value[i] ?? ''; b.classList.remove('bad'); });
    },
  };
}

// Curtis et al.'s swatch charts: each paint over white and over black, split diagonally.
function paintControl(entry) {
  const current = element('span', { class: 'paint-name' });
  const swatches = element('span', { class: 'swatches', role: 'radiogroup', 'aria-label': entry.key, 'data-path': entry.path });
  const buttons = new Map();
  for (const paint of scene.paints) {
    const button = element('button', {
      type: 'button', class: 'swatch' + (paint.builtin ? '' : ' scene-paint'), 'data-paint': paint.name,
      'data-path': entry.path, 'data-part': `paint:${paint.name}`, role: 'radio',
      title: `${paint.name}${paint.builtin ? '' : ' (scene paint)'}: over white ${paint.over_white}, over black ${paint.over_black}`,
      'aria-label': paint.name, onclick: () => edit(entry.path, paint.name),
    });
    button.style.background = `linear-gradient(135deg, ${paint.over_white} 0 50%, ${paint.over_black} 50% 100%)`;
    buttons.set(paint.name, button);
    swatches.append(button);
  }
  return {
    element: element('span', { class: 'control paint' }, swatches, current),
    set(value) {
      for (const [name, button] of buttons) {
        const on = name === value;
        button.classList.toggle('current', on);
        button.setAttribute('aria-checked', on ? 'true' : 'false');
      }
      current.textContent = typeof value === 'string' ? value : `custom ${JSON.stringify(value)}`;
    },
  };
}

function objectControl(entry) {
  const box = element('input', { type: 'checkbox', 'data-path': entry.path, 'aria-label': `${entry.key} enabled` });
  box.addEventListener('change', () => {
    if (box.checked) openGroups.set(entry.path, true);
    edit(entry.path, box.checked ? {} : undefined);
  });
  return {
    element: element('span', { class: 'control' }, box, element('span', { class: 'small', text: 'enabled' })),
    set(value, present) { box.checked = present && value !== null && typeof value === 'object'; },
  };
}

function textControl(entry, json) {
  const input = element('input', { type: 'text', spellcheck: 'false', 'data-path': entry.path, 'aria-label': entry.key });
  const parse = () => {
    const text = input.value.trim();
    if (!json) return { ok: true, value: input.value };
    if (text === '') return { ok: true, value: undefined };
    try { return { ok: true, value: JSON.parse(text) }; } catch { return { ok: false }; }
  };
  if (json) input.addEventListener('input', () => input.classList.toggle('bad', !parse().ok));
  input.addEventListener('change', () => {
    const parsed = parse();
    input.classList.toggle('bad', !parsed.ok);
    if (parsed.ok) edit(entry.path, parsed.value);
  });
  return {
    element: element('span', { class: 'control text' + (json ? ' json' : '') }, input),
    set(value) {
      input.value = json ? (value === null || value === undefined ? '' : JSON.stringify(value)) : (value ?? '');
      input.classList.remove('bad');
    },
  };
}

// ---------------------------------------------------------------- views and breakdown
function buildViews() {
  const select = $('#view');
  const ids = scene.views.map((v) => v.id);
  if (!ids.includes(currentView)) currentView = 'color';
  const same = select.options.length === scene.views.length &&
    scene.views.every((v, i) => select.options[i].value === v.id && select.options[i].textContent === v.label);
  if (!same) select.replaceChildren(...scene.views.map((v) => element('option', { value: v.id, text: v.label })));
  select.value = currentView;
}

$('#view').addEventListener('change', () => {
  currentView = $('#view').value;
  preview.abortOlder(Infinity);
  pump();
});

// The tiles: each paint layer alone, then the composite (colour), at a middle level.
const breakdown = { gen: -1, tiles: [] };

function breakdownLevel() { return Math.max(0, scene.levels.length - 2); }

function buildBreakdown() {
  const views = scene.views.filter((v) => v.id.startsWith('layer:'));
  const wanted = [...views.map((v) => ({ id: v.id, label: v.label })), { id: 'color', label: 'composite (colour)' }];
  const same = breakdown.tiles.length === wanted.length && breakdown.tiles.every((t, i) => t.id === wanted[i].id);
  if (same) {
    breakdown.tiles.forEach((t, i) => { t.caption.textContent = wanted[i].label; });
    return;
  }
  const level = scene.levels[breakdownLevel()];
  breakdown.tiles = wanted.map((w) => {
    const image = element('img', { alt: w.label, width: level.width, height: level.height, 'data-view': w.id });
    const caption = element('figcaption', { text: w.label });
    return { id: w.id, image, caption, gen: -1, figure: element('figure', { class: 'tile' }, image, caption) };
  });
  $('#breakdown').replaceChildren(...breakdown.tiles.map((t) => t.figure));
}

$('#breakdown-toggle').addEventListener('click', () => {
  breakdownOpen = !breakdownOpen;
  $('#breakdown-toggle').setAttribute('aria-pressed', String(breakdownOpen));
  $('#breakdown').hidden = !breakdownOpen;
  if (breakdownOpen && scene) { buildBreakdown(); pump(); }
});

// ---------------------------------------------------------------- progressive preview
// One loop fetches one image at a time: the main preview's levels in order, then the
// breakdown tiles; it re-reads the wanted generation before each request.
const preview = {
  gen: -1, level: -1, view: null, url: null, stale: -1, controller: null, controllerGen: -1, busy: false,
  abortOlder(generation) {
    if (this.controller && this.controllerGen < generation) this.controller.abort();
  },
};
const DRAG_LEVELS = 2;

function nextJob() {
  if (!scene) return null;
  const gen = scene.generation, n = scene.levels.length;
  if (gen === preview.stale) return null;
  const same = preview.gen === gen && preview.view === currentView;
  const level = same ? preview.level + 1 : 0;
  const cap = moving ? Math.min(DRAG_LEVELS, n) - 1 : n - 1;
  if (level <= cap) return { kind: 'main', gen, level, view: currentView };
  if (moving || !breakdownOpen || level <= n - 1) return null;
  const tile = breakdown.tiles.find((t) => t.gen !== gen);
  return tile ? { kind: 'tile', gen, level: breakdownLevel(), view: tile.id, tile } : null;
}

async function pump() {
  if (preview.busy) return;
  preview.busy = true;
  try {
    for (let job = nextJob(); job; job = nextJob()) {
      setRefining(true);
      const controller = new AbortController();
      preview.controller = controller;
      preview.controllerGen = job.gen;
      let response, blob;
      try {
        response = await fetch(`/api/preview?generation=${job.gen}&level=${job.level}&view=${encodeURIComponent(job.view)}`,
          { signal: controller.signal });
        if (response.ok) blob = await response.blob();
      } catch (error) {
        if (controller.signal.aborted) continue;
        showError({ error: `preview failed: ${error.message}` });
        break;
      } finally {
        preview.controller = null;
      }
      if (response.status === 409) {
        // Stale: a newer generation exists (or is on its way); stop this one.
        if (scene.generation === job.gen) preview.stale = job.gen;
        continue;
      }
      if (!response.ok) {
        showError(await response.json().catch(() => null), response.status);
        preview.stale = job.gen;
        break;
      }
      if (job.kind === 'tile') {
        showTile(job, blob);
      } else if (job.view === currentView && job.gen >= preview.gen) {
        await showLevel(job, blob, response);
      }
    }
  } finally {
    preview.busy = false;
    setRefining(false);
  }
}

async function showLevel(job, blob, response) {
  const url = URL.createObjectURL(blob);
  const level = scene.levels[job.level] ?? { width: '?', height: '?', spp: '?' };
  img.src = url;
  try { await img.decode(); } catch { /* shown anyway once loaded */ }
  if (preview.url) URL.revokeObjectURL(preview.url);
  Object.assign(preview, { url, gen: job.gen, level: job.level, view: job.view });
  const last = job.level === scene.levels.length - 1;
  img.classList.toggle('coarse', !last);
  img.dataset.generation = String(job.gen);
  img.dataset.level = String(job.level);
  img.dataset.view = job.view;
  const header = response.headers.get('X-Limner-Milliseconds');
  const ms = header !== null && Number.isFinite(Number(header)) ? Math.round(Number(header)) : null;  // "12.345000"
  const view = scene.views.find((v) => v.id === job.view);
  $('#status').textContent = `generation ${job.gen} · level ${job.level + 1}/${scene.levels.length} · ` +
    `${level.width}×${level.height} · ${level.spp} spp` + (ms === null ? '' : Number(header) === 0 ? ' · cached' : ` · ${ms} ms`) +
    (job.view !== 'color' && view ? ` · ${view.label}` : '');
}

function showTile(job, blob) {
  const old = job.tile.image.src;
  job.tile.image.src = URL.createObjectURL(blob);
  if (old.startsWith('blob:')) URL.revokeObjectURL(old);
  job.tile.gen = job.gen;
  job.tile.image.dataset.generation = String(job.gen);
}

// ---------------------------------------------------------------- camera
const vec = {
  add: (a, b) => a.map((x, i) => x + b[i]),
  sub: (a, b) => a.map((x, i) => x - b[i]),
  scale: (a, s) => a.map((x) => x * s),
  dot: (a, b) => a.reduce((s, x, i) => s + x * b[i], 0),
  cross: (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]],
  length: (a) => Math.hypot(...a),
  normalize: (a) => { const l = Math.hypot(...a) || 1; return a.map((x) => x / l); },
  // Rodrigues: v rotated by angle around the unit axis k.
  rotate: (v, k, angle) => {
    const c = Math.cos(angle), s = Math.sin(angle);
    const kv = vec.cross(k, v), d = vec.dot(k, v);
    return v.map((x, i) => x * c + kv[i] * s + k[i] * d * (1 - c));
  },
};
const round = (v) => v.map((x) => Math.round(x * 1e5) / 1e5);
const isVec3 = (v) => Array.isArray(v) && v.length === 3 && v.every(Number.isFinite);

// The camera as the document gives it, filled in from the resolved one. Without an
// explicit camera (automatic framing or a glTF camera) the resolved one is written out.
function editableCamera() {
  const resolved = scene.camera;
  if (!doc.camera || typeof doc.camera !== 'object' || Array.isArray(doc.camera)) {
    const camera = { type: resolved.type === 'orthographic' ? 'orthographic' : 'perspective' };
    if (camera.type === 'orthographic') camera.height = resolved.ortho_height;
    else camera.fov = resolved.fov;
    camera.position = [...resolved.position];
    camera.look_at = [...resolved.look_at];
    camera.up = [...resolved.up];
    change('/camera', camera);
    // An imported camera's aspect ratio may have set the image size; keep that size.
    const size = scene.render_size;
    if (size && (!doc.render || typeof doc.render !== 'object')) change('/render', {});
    if (size && doc.render.width === undefined && doc.render.height === undefined) {
      change('/render/width', size.width);
      change('/render/height', size.height);
    }
  }
  const camera = doc.camera;
  return {
    position: isVec3(camera.position) ? camera.position : resolved.position,
    look: isVec3(camera.look_at) ? camera.look_at : resolved.look_at,
    up: vec.normalize(isVec3(camera.up) ? camera.up : resolved.up),
    ortho: (camera.type ?? resolved.type) === 'orthographic',
    fov: Number.isFinite(camera.fov) ? camera.fov : resolved.fov,
    height: Number.isFinite(camera.height) ? camera.height : resolved.ortho_height,
  };
}

function writeCamera(position, look) {
  change('/camera/position', round(position));
  change('/camera/look_at', round(look));
  for (const p of ['/camera/position', '/camera/look_at']) rows.get(p)?.update();
  refreshLabels();
  scheduleSend();
}

function orbit(dx, dy) {
  const c = editableCamera();
  let offset = vec.sub(c.position, c.look);
  const distance = vec.length(offset);
  offset = vec.rotate(offset, c.up, -dx * 0.008);
  // Tilt about the camera's right axis, kept clear of the up pole.
  const polar = Math.acos(Math.max(-1, Math.min(1, vec.dot(vec.normalize(offset), c.up))));
  const target = Math.max(0.02, Math.min(Math.PI - 0.02, polar - dy * 0.008));
  const right = vec.normalize(vec.cross(c.up, offset));
  offset = vec.rotate(offset, right, target - polar);  // dragging down raises the eye
  writeCamera(vec.add(c.look, vec.scale(vec.normalize(offset), distance)), c.look);
}

function pan(dx, dy) {
  const c = editableCamera();
  const offset = vec.sub(c.position, c.look);
  const forward = vec.normalize(vec.scale(offset, -1));
  const right = vec.normalize(vec.cross(forward, c.up));
  const up = vec.cross(right, forward);
  const height = img.clientHeight || 1;
  // World size of one screen pixel at the look_at distance.
  const pixel = c.ortho ? c.height / height : 2 * vec.length(offset) * Math.tan((c.fov * Math.PI) / 360) / height;
  const delta = vec.add(vec.scale(right, -dx * pixel), vec.scale(up, dy * pixel));
  writeCamera(vec.add(c.position, delta), vec.add(c.look, delta));
}

function zoom(deltaY) {
  const c = editableCamera();
  const factor = Math.exp(Math.max(-200, Math.min(200, deltaY)) * 0.0015);
  if (c.ortho) {
    change('/camera/height', Math.round(Math.max(1e-4, c.height * factor) * 1e5) / 1e5);
    rows.get('/camera/height')?.update();
    scheduleSend();
    return;
  }
  const offset = vec.sub(c.position, c.look);
  const distance = Math.max(1e-3, vec.length(offset) * factor);
  writeCamera(vec.add(c.look, vec.scale(vec.normalize(offset), distance)), c.look);
}

// While the mouse moves only the low levels are fetched; the rest once it rests.
let restTimer = null;
function moved() {
  moving = true;
  clearTimeout(restTimer);
  restTimer = setTimeout(() => { moving = false; pump(); }, 160);
}

const drag = { id: null, x: 0, y: 0, mode: 'orbit' };
const viewport = $('#viewport');
viewport.addEventListener('contextmenu', (event) => event.preventDefault());
viewport.addEventListener('pointerdown', (event) => {
  if (!scene || drag.id !== null) return;
  drag.id = event.pointerId;
  drag.x = event.clientX;
  drag.y = event.clientY;
  drag.mode = event.button === 2 || event.shiftKey || event.button === 1 ? 'pan' : 'orbit';
  viewport.setPointerCapture(event.pointerId);
  viewport.classList.add('dragging');
  event.preventDefault();
});
viewport.addEventListener('pointermove', (event) => {
  if (event.pointerId !== drag.id) return;
  const dx = event.clientX - drag.x, dy = event.clientY - drag.y;
  if (dx === 0 && dy === 0) return;
  drag.x = event.clientX;
  drag.y = event.clientY;
  moved();
  if (drag.mode === 'pan') pan(dx, dy);
  else orbit(dx, dy);
});
const endDrag = (event) => {
  if (event.pointerId !== drag.id) return;
  drag.id = null;
  viewport.classList.remove('dragging');
};
viewport.addEventListener('pointerup', endDrag);
viewport.addEventListener('pointercancel', endDrag);
viewport.addEventListener('wheel', (event) => {
  if (!scene) return;
  event.preventDefault();
  moved();
  zoom(event.deltaMode === 1 ? event.deltaY * 16 : event.deltaY);
}, { passive: false });

// ---------------------------------------------------------------- save
async function save() {
  const result = $('#save-result');
  const path = $('#save-path').value.trim() || $('#save-path').placeholder;
  result.className = '';
  result.textContent = 'saving…';
  await settled();  // the server saves its current document: let the last edit land first
  const note = sender.refused ? ' (the last change was refused, see above: saved the last accepted scene)' : '';
  try {
    const response = await fetch('/api/save', {
      method: 'POST', headers: { 'content-type': 'application/json' },
      body: JSON.stringify({ path, overwrite: $('#save-overwrite').checked }),
    });
    const body = await response.json().catch(() => null);
    if (response.ok && body) {
      result.className = 'ok';
      result.textContent = `saved ${body.path}` + (body.backup ? `, backup ${body.backup}` : '') +
        (Number.isFinite(body.bytes) ? ` (${body.bytes} bytes)` : '') + note;
    } else {
      result.className = 'failed';
      const message = body && body.error ? body.error : `HTTP ${response.status}`;
      result.textContent = message + (response.status === 409 ? ' — tick "overwrite" to replace it' : '');
    }
  } catch (error) {
    result.className = 'failed';
    result.textContent = `save failed: ${error.message}`;
  }
}

$('#save').addEventListener('click', save);
$('#save-path').addEventListener('keydown', (event) => { if (event.key === 'Enter') save(); });
window.addEventListener('keydown', (event) => {
  if ((event.ctrlKey || event.metaKey) && event.key.toLowerCase() === 's') {
    event.preventDefault();
    save();
  }
});

// ---------------------------------------------------------------- start
async function start() {
  for (;;) {
    try {
      const response = await fetch('/api/scene');
      const body = await response.json();
      if (!response.ok) throw new Error(body && body.error ? body.error : `HTTP ${response.status}`);
      accept(body);
      return;
    } catch (error) {
      $('#status').textContent = `waiting for the server: ${error.message}`;
      await new Promise((resolve) => setTimeout(resolve, 1000));
    }
  }
}

start();

"""limner as a Blender render engine (docs/blender.md).

F12 and animation renders hand the evaluated scene of each frame to limner:
the meshes with their modifiers applied (subdivision surfaces at their render
levels), the materials' Principled base colour and image textures, the
camera, the lights and the frame go through Blender's own glTF exporter into
a temporary .glb that a limner scene imports; the world colour is the paper,
the render size and the look come from the Render properties, and each
material's and object's limner panel (properties.py, panels.py) may give it
a style of its own (styles.py). The combined image and the AOVs of the
enabled passes (passes.py) come back into the render result through the
Python module `limner` (built with limner: build/python, or installed with
`cmake --install`).
"""

bl_info = {
    "name": "limner",
    "author": "limner",
    "version": (0, 1, 0),
    "blender": (3, 4, 0),
    "location": "Render Properties > Render Engine > limner",
    "description": "Watercolor, painterly and line drawing renders by limner",
    "category": "Render",
}

import os
import tempfile

import bpy
import numpy

from . import panels, passes, properties, styles

# The groups generated from limner's schema at registration (properties.LookGroups), None before.
GROUPS = None

LOOKS = [
    ("watercolor", "Watercolor", "Kubelka-Munk washes (Lum & Ma 2001)"),
    ("painterly", "Painterly", "Brush-stroke layers (Pal 2004)"),
    ("lines", "Lines", "Feature lines: silhouettes, creases, borders"),
    ("phong", "Phong", "The photographic reference"),
]


class LimnerSettings(bpy.types.PropertyGroup):
    look: bpy.props.EnumProperty(name="Look", items=LOOKS, default="watercolor",
                                 description="The look every object is painted in")
    spp: bpy.props.IntProperty(name="Samples", default=4, min=1, max=1024, description="Samples per pixel")
    threads: bpy.props.IntProperty(name="Threads", default=0, min=0, max=1024,
                                   description="Render threads; 0 = all cores (the image is the same for any count)")
    effects: bpy.props.BoolProperty(name="Paper and Media", default=True,
                                    description="The paper's grain and relief and the watercolor's media effects")
    aovs: bpy.props.StringProperty(
        name="AOV Passes", default="",
        description="limner AOVs to add as render passes of their own names, comma-separated (lines.alpha, "
                    "layer0.thickness, P, uv, objectid…; docs/rendering.md lists them); Depth, Normal, Vector and "
                    "Object Index come from the View Layer's passes")


def world_colour(scene):
    """The world's background colour (linear): the Background node's, else the world colour."""
    world = scene.world
    if world is None:
        return (1.0, 1.0, 1.0)
    if world.use_nodes and world.node_tree:
        for node in world.node_tree.nodes:
            if node.type == "BACKGROUND":
                return tuple(node.inputs["Color"].default_value[:3])
    return tuple(world.color[:3])


def hex_colour(linear):
    """A linear colour as the scene format's "#rrggbb" (sRGB-encoded, as limner reads it)."""
    def encode(c):
        c = min(max(c, 0.0), 1.0)
        return 12.92 * c if c <= 0.0031308 else 1.055 * c ** (1 / 2.4) - 0.055
    return "#" + "".join(f"{round(encode(c) * 255):02x}" for c in linear)


def export_frame(scene, folder, animated=False):
    """The scene at the current frame as a .glb (Blender's glTF exporter, modifiers applied, Y up); `animated`:
    with its animation over the frame range, sampled every frame (frame f at f/fps, as limner reads glTF), so
    that limner sees the frames around the current one (motion vectors)."""
    path = os.path.join(folder, "frame.glb")
    bpy.ops.export_scene.gltf(filepath=path, export_format="GLB", export_apply=True, export_cameras=True,
                              export_lights=True, export_materials="EXPORT", export_animations=animated,
                              export_frame_range=True, export_force_sampling=True,
                              use_renderable=True, export_yup=True, export_current_frame=not animated)
    return path


def scene_description(depsgraph, glb, width, height, animated=False):
    """The limner scene (a dict in docs/scene-format.md's format) that renders `glb` as Blender would frame it."""
    scene = depsgraph.scene
    settings = scene.limner
    paper = hex_colour(world_colour(scene))
    own_styles, assign, all_styled = styles.style_entries(depsgraph, GROUPS)
    description = {
        "render": {"width": width, "height": height, "spp": settings.spp, "paper": paper, "background": paper,
                   "effects": settings.effects},
        "import": {"file": glb},
        "styles": own_styles,
    }
    if not all_styled:  # the render's look for what no material or object style paints
        description["styles"]["default"] = {"look": settings.look}
    if assign:
        description["assign"] = assign
    if scene.camera is not None:
        description["camera"] = scene.camera.name
    if animated:
        description["animation"] = {"frames": [scene.frame_start, scene.frame_end],
                                    "fps": scene.render.fps / scene.render.fps_base}
    return description


def render_size(scene):
    scale = scene.render.resolution_percentage / 100.0
    return int(scene.render.resolution_x * scale), int(scene.render.resolution_y * scale)


def limner_scene(depsgraph, folder, animated=False):
    """The limner.Scene of `depsgraph`'s scene, its glTF written into `folder` (kept while it renders): the
    current frame, or (`animated`) the frame range, whose current frame is to be rendered."""
    import limner  # the module: build/python on PYTHONPATH, or installed
    scene = depsgraph.scene
    width, height = render_size(scene)
    glb = export_frame(scene, folder, animated)
    return limner.Scene(scene_description(depsgraph, glb, width, height, animated), directory=folder)


def rows_up(values):
    """(height, width, channels) top row first as Blender's pass rect: bottom row first, (pixels, channels)."""
    return numpy.ascontiguousarray(values[::-1].reshape(-1, values.shape[2]), dtype=numpy.float32)


class LimnerRenderEngine(bpy.types.RenderEngine):
    bl_idname = "LIMNER"
    bl_label = "limner"
    bl_use_preview = False

    def render(self, depsgraph):
        try:
            import limner
        except ImportError as error:
            self.report({"ERROR"}, f"limner: {error} (docs/blender.md § Install)")
            return

        scene = depsgraph.scene
        width, height = render_size(scene)
        wanted = passes.wanted(scene, depsgraph.view_layer)
        with tempfile.TemporaryDirectory(prefix="limner-blender-") as folder:
            self.update_stats("limner", "exporting the scene")
            try:
                # Motion needs the frames around this one: then the animation is exported too.
                animated = any(each.aov == "motion" for each in wanted)
                limner_scene_ = limner_scene(depsgraph, folder, animated)
                self.update_stats("limner", "rendering")
                image = limner_scene_.render(scene.frame_current if animated else None,
                                             aovs=passes.aovs_of(wanted), threads=scene.limner.threads,
                                             progress=self.progress)
                objects = limner_scene_.info()["objects"] if any(p.name == "IndexOB" for p in wanted) else []
            except limner.Cancelled:
                return
            except limner.Error as error:
                self.report({"ERROR"}, str(error))
                return
        result = self.begin_result(0, 0, width, height)
        layer = result.layers[0]
        # Blender's rows go bottom-up; its combined pass is linear, premultiplied RGBA, as limner's.
        # A (pixels, channels) float32 array is taken as a buffer: 4x faster than a list (1.6 s for 1080p).
        layer.passes["Combined"].rect = rows_up(image["rgba"])
        for each in wanted:
            layer.passes[each.name].rect = rows_up(passes.pass_pixels(each, image, objects, depsgraph))
        self.end_result(result)
        # On the final result (as Cycles stamps its own), which files and the compositor read.
        final = self.get_result()
        for key, value in passes.cryptomatte_stamps(limner, image, depsgraph.view_layer.name).items():
            final.stamp_data_add_field(key, value)

    def update_render_passes(self, scene=None, renderlayer=None):
        self.register_pass(scene, renderlayer, "Combined", 4, "RGBA", "COLOR")
        for each in passes.wanted(scene, renderlayer):
            self.register_pass(scene, renderlayer, each.name, each.channels, each.channel_ids, each.kind)

    def progress(self, fraction):
        self.update_progress(fraction)
        return not self.test_break()


class RENDER_PT_limner(bpy.types.Panel):
    bl_label = "limner"
    bl_space_type = "PROPERTIES"
    bl_region_type = "WINDOW"
    bl_context = "render"
    COMPAT_ENGINES = {"LIMNER"}

    @classmethod
    def poll(cls, context):
        return context.engine in cls.COMPAT_ENGINES

    def draw(self, context):
        settings = context.scene.limner
        layout = self.layout
        if GROUPS is None:
            layout.label(text="The Python module limner was not found (docs/blender.md § Install)", icon="ERROR")
        layout.use_property_split = True
        layout.prop(settings, "look")
        layout.prop(settings, "spp")
        layout.prop(settings, "effects")
        layout.prop(settings, "threads")
        layout.prop(settings, "aovs")
        passes_column = layout.column(heading="Passes")
        for toggle in passes.PASS_TOGGLES:
            passes_column.prop(context.view_layer, toggle)


# Blender's own panels (dimensions, output, colour management…) shown for limner too.
PANELS_SHOWN = ["RENDER_PT_format", "RENDER_PT_frame_range", "RENDER_PT_output", "RENDER_PT_color_management",
                "DATA_PT_camera", "DATA_PT_lens", "DATA_PT_light", "WORLD_PT_context_world", "MATERIAL_PT_preview",
                "EEVEE_MATERIAL_PT_context_material"]

CLASSES = [LimnerSettings, LimnerRenderEngine, RENDER_PT_limner]
GENERATED = []  # the classes made from limner's schema, registered after CLASSES


def register():
    global GROUPS
    for cls in CLASSES:
        bpy.utils.register_class(cls)
    bpy.types.Scene.limner = bpy.props.PointerProperty(type=LimnerSettings)
    try:
        import limner  # the schema the material and object properties are made from
    except ImportError:
        GROUPS = None  # the render panel says so; a render reports the missing module
        register_panels_shown()
        return
    GROUPS = properties.LookGroups(limner)
    GENERATED[:] = GROUPS.classes() + [properties.settings_class(GROUPS)] + panels.CLASSES + panels.make_panels(GROUPS)
    for cls in GENERATED:
        bpy.utils.register_class(cls)
    settings = GENERATED[len(GROUPS.classes())]
    bpy.types.Material.limner = bpy.props.PointerProperty(type=settings)
    bpy.types.Object.limner = bpy.props.PointerProperty(type=settings)
    register_panels_shown()


def register_panels_shown():
    for name in PANELS_SHOWN:
        panel = getattr(bpy.types, name, None)
        if panel is not None and hasattr(panel, "COMPAT_ENGINES"):
            panel.COMPAT_ENGINES.add("LIMNER")


def unregister():
    for name in PANELS_SHOWN:
        panel = getattr(bpy.types, name, None)
        if panel is not None and hasattr(panel, "COMPAT_ENGINES"):
            panel.COMPAT_ENGINES.discard("LIMNER")
    if GENERATED:
        del bpy.types.Material.limner
        del bpy.types.Object.limner
    for cls in reversed(GENERATED):
        bpy.utils.unregister_class(cls)
    GENERATED.clear()
    del bpy.types.Scene.limner
    for cls in reversed(CLASSES):
        bpy.utils.unregister_class(cls)

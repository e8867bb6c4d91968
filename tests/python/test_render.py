# Rendering through the module equals rendering with the CLI, AOVs have the
# shapes and values the scene's geometry gives, and the image is the same for
# any thread count.
import numpy as np
import pytest

import limner
from conftest import SPHERE_SCENE, decode_png, run_cli


def srgb8(linear):
    """IEC 61966-2-1's encoding to 8 bits, written here from the standard."""
    linear = np.clip(linear, 0.0, 1.0)
    encoded = np.where(linear <= 0.0031308, 12.92 * linear, 1.055 * np.power(linear, 1 / 2.4) - 0.055)
    return np.floor(encoded * 255 + 0.5)


def test_the_image_is_the_cli_png_of_the_same_scene(sphere_file, tmp_path):
    run_cli("render", sphere_file, "-o", tmp_path / "cli.png", "--quiet")
    cli_bytes = (tmp_path / "cli.png").read_bytes()
    image = limner.Scene(sphere_file).render()
    # The same writer: the same file, byte for byte.
    image.write(tmp_path / "module.png")
    assert (tmp_path / "module.png").read_bytes() == cli_bytes
    assert image.png() == cli_bytes
    # And the array is what the CLI's PNG holds, decoded and compared pixel by pixel.
    width, height, rows = decode_png(cli_bytes)
    decoded = np.frombuffer(b"".join(rows), dtype=np.uint8).reshape(height, width, 4).astype(np.float64)
    rgba = image["rgba"]
    assert rgba.dtype == np.float32 and rgba.shape == (height, width, 4)
    alpha = rgba[..., 3:4].astype(np.float64)
    straight = np.where(alpha > 0, rgba[..., :3] / np.maximum(alpha, 1e-12), 0.0)
    assert np.abs(srgb8(straight) - decoded[..., :3]).max() <= 1
    assert np.abs(np.floor(alpha[..., 0] * 255 + 0.5) - decoded[..., 3]).max() <= 1
    assert np.array_equal(np.asarray(image), rgba)


def test_a_dict_renders_as_its_file(sphere_file):
    # The pixels; the files differ in the scene's name in their metadata.
    assert np.array_equal(limner.Scene(SPHERE_SCENE).render()["rgba"], limner.Scene(sphere_file).render()["rgba"])


def test_aovs_have_their_channels_and_the_geometry_of_the_sphere():
    image = limner.Scene(SPHERE_SCENE).render(aovs=["N", "P", "Z", "uv", "objectid"])
    h, w = 36, 48
    assert image.aovs == ["N", "P", "Z", "uv", "objectid"]
    assert set(image.keys()) == {"rgba", "N", "P", "Z", "uv", "objectid"}
    assert image.channels[:4] == ["R", "G", "B", "A"]
    assert "N.X" in image.channels and "uv.U" in image.channels
    shapes = {name: image[name].shape for name in image.keys()}
    assert shapes == {"rgba": (h, w, 4), "N": (h, w, 3), "P": (h, w, 3), "Z": (h, w, 1), "uv": (h, w, 2),
                      "objectid": (h, w, 1)}
    # The unit sphere seen from (0, 0, 5): at the image centre the eye is 4 away,
    # the surface faces the camera and lies at z = 1; the corners see nothing.
    cy, cx = h // 2, w // 2
    assert image["Z"][cy, cx, 0] == pytest.approx(4.0, abs=0.01)
    assert image["N"][cy, cx] == pytest.approx([0, 0, 1], abs=0.05)
    assert image["P"][cy, cx, 2] == pytest.approx(1.0, abs=0.01)
    assert image["objectid"][cy, cx, 0] == 1 and image["objectid"][0, 0, 0] == 0
    # Where the sphere faces the camera (a pixel's samples then span a small
    # patch, whose mean point lies just under the surface), P is on it and N
    # is its unit normal P.
    facing = (image["objectid"][..., 0] == 1) & (image["N"][..., 2] > 0.8)
    assert facing.sum() > 50
    radius = np.linalg.norm(image["P"][facing], axis=1)
    assert radius == pytest.approx(np.ones_like(radius), abs=0.01)
    normal = image["N"][facing] / np.linalg.norm(image["N"][facing], axis=1, keepdims=True)
    assert np.abs(normal - image["P"][facing] / radius[:, None]).max() < 0.05


def test_all_aovs_and_a_missing_one():
    image = limner.Scene(SPHERE_SCENE).render(aovs=["all"])
    assert {"N", "P", "Z", "uv", "objectid"} <= set(image.aovs)
    assert any(name.startswith("layer0.") for name in image.aovs)  # the watercolor's own
    with pytest.raises(KeyError, match="did you mean 'N'"):
        limner.Scene(SPHERE_SCENE).render(aovs=["N"])["NN"]
    with pytest.raises(limner.BadInput, match="unknown AOV 'Nrm'") as raised:
        limner.Scene(SPHERE_SCENE).render(aovs=["Nrm"])
    assert raised.value.file == "aovs=Nrm"


def test_one_and_two_threads_give_the_same_image():
    scene = limner.Scene(SPHERE_SCENE)
    one = scene.render(threads=1, aovs=["N", "Z", "layer0.thickness"])
    two = scene.render(threads=2, aovs=["N", "Z", "layer0.thickness"])
    for name in one.keys():
        assert np.array_equal(one[name], two[name]), name
    with pytest.raises(limner.BadInput, match="threads"):
        scene.render(threads=-1)


def test_the_exr_holds_every_aov_as_the_cli_writes_it(sphere_file, tmp_path):
    run_cli("render", sphere_file, "-o", tmp_path / "cli.exr", "--aov", "N,Z", "--quiet")
    limner.Scene(sphere_file).render(aovs=["N", "Z"]).write(tmp_path / "module.exr")
    assert (tmp_path / "module.exr").read_bytes() == (tmp_path / "cli.exr").read_bytes()


def test_a_look_override_is_the_cli_look_option(sphere_file, tmp_path):
    run_cli("render", sphere_file, "--look", "phong", "-o", tmp_path / "cli.png", "--quiet")
    assert limner.Scene(sphere_file).render(look="phong").png() == (tmp_path / "cli.png").read_bytes()
    with pytest.raises(limner.BadInput, match="did you mean 'phong'"):
        limner.Scene(sphere_file).render(look="phongg")


def test_repr_png_is_the_png():
    image = limner.Scene(SPHERE_SCENE).render()
    assert image._repr_png_() == image.png()
    assert image._repr_png_()[:8] == b"\x89PNG\r\n\x1a\n"


def _kinds(scene):
    return {kind["kind"]: kind for kind in scene.cache_stats()}


def test_a_scene_keeps_its_preparation_and_another_shares_none(sphere_file):
    scene = limner.Scene(sphere_file)
    first = scene.render()
    built = _kinds(scene)
    assert built["subdivision"]["builds"] >= 1 and built["bvh"]["builds"] >= 1
    for key in ("entries", "bytes", "hits", "misses", "builds", "build_seconds", "evictions"):
        assert key in built["bvh"]
    # A colour is not prepared: the second render finds everything.
    scene["render.paper"] = "#ffeedd"
    scene.render()
    again = _kinds(scene)
    for kind in ("subdivision", "bvh"):
        assert again[kind]["builds"] == built[kind]["builds"], kind
        assert again[kind]["hits"] > built[kind]["hits"], kind
    # Another Scene of the same file has a cache of its own.
    other = limner.Scene(sphere_file)
    other.render()
    assert _kinds(other)["bvh"]["hits"] < again["bvh"]["hits"]
    assert np.array_equal(other.render()["rgba"], first["rgba"])

# Image.write's output options: the CLI's --output-colorspace and
# --exr-multipart, through the same writers, checked as the CLI checks them.
import numpy
import pytest

import limner
from conftest import SPHERE_SCENE, decode_png, run_cli

# An OpenColorIO config with one output space whose curve is known in closed form: linear → x^(1/2).
OCIO_CONFIG = """ocio_profile_version: 2
roles:
  default: linear
  scene_linear: linear
displays:
  screen:
    - !<View> {name: root, colorspace: root}
colorspaces:
  - !<ColorSpace>
    name: linear
    isdata: false
  - !<ColorSpace>
    name: root
    isdata: false
    from_scene_reference: !<ExponentTransform> {value: [2, 2, 2, 1], direction: inverse}
"""


@pytest.fixture(scope="module")
def image():
    return limner.Scene(SPHERE_SCENE).render()


def straight_rgb(image):
    rgba = image["rgba"].astype(numpy.float64)
    alpha = rgba[..., 3:4]
    return numpy.where(alpha > 0, rgba[..., :3] / numpy.maximum(alpha, 1e-12), 0.0), rgba[..., 3]


def png_array(path):
    width, height, rows = decode_png(path.read_bytes())
    return numpy.frombuffer(b"".join(rows), dtype=numpy.uint8).reshape(height, width, 4).astype(numpy.float64)


def test_linear_png_is_the_straight_linear_colour(image, tmp_path):
    image.write(tmp_path / "linear.png", colorspace="linear")
    pixels = png_array(tmp_path / "linear.png")
    rgb, alpha = straight_rgb(image)
    covered = alpha > 0.99  # painted looks: the paper is behind everything
    assert covered.all()
    expected = numpy.round(numpy.clip(rgb, 0, 1) * 255)
    assert numpy.abs(pixels[..., :3] - expected).max() <= 1
    assert numpy.abs(pixels[..., 3] - numpy.round(alpha * 255)).max() <= 1, "alpha is never transformed"


def test_an_ocio_colour_space_applies_its_curve(image, tmp_path):
    config = tmp_path / "config.ocio"
    config.write_text(OCIO_CONFIG)
    image.write(tmp_path / "root.png", colorspace="root", ocio_config=str(config))
    pixels = png_array(tmp_path / "root.png")
    rgb, _ = straight_rgb(image)
    expected = numpy.round(numpy.sqrt(numpy.clip(rgb, 0, 1)) * 255)
    assert numpy.abs(pixels[..., :3] - expected).max() <= 1


def test_colorspace_is_the_cli_option(sphere_file, tmp_path):
    run_cli("render", sphere_file, "-o", tmp_path / "cli.png", "--output-colorspace", "linear", "--quiet")
    limner.Scene(sphere_file).render().write(tmp_path / "module.png", colorspace="linear")
    assert (tmp_path / "cli.png").read_bytes() == (tmp_path / "module.png").read_bytes()


def test_exr_multipart_is_the_cli_option(sphere_file, tmp_path):
    run_cli("render", sphere_file, "-o", tmp_path / "cli.exr", "--aov", "N,Z", "--exr-multipart", "--quiet")
    limner.Scene(sphere_file).render(aovs=["N", "Z"]).write(tmp_path / "module.exr", exr_multipart=True)
    data = (tmp_path / "module.exr").read_bytes()
    assert data[:4] == b"\x76\x2f\x31\x01"
    assert data[5] & 0x10, "the version field's multipart bit (0x1000) is set"
    assert data == (tmp_path / "cli.exr").read_bytes()
    limner.Scene(sphere_file).render(aovs=["N", "Z"]).write(tmp_path / "single.exr")
    assert not (tmp_path / "single.exr").read_bytes()[5] & 0x10, "one part by default"


def test_bad_options_are_bad_input(image, tmp_path):
    with pytest.raises(limner.BadInput) as raised:
        image.write(tmp_path / "a.png", exr_multipart=True)
    assert raised.value.file == "exr_multipart=True"
    with pytest.raises(limner.BadInput) as raised:
        image.write(tmp_path / "a.png", colorspace="lineer")
    assert "linear" in str(raised.value) and raised.value.file == "colorspace=lineer"
    assert not (tmp_path / "a.png").exists(), "nothing written"


def test_cryptomatte_aovs_have_their_ranked_channels(tmp_path):
    image = limner.Scene(SPHERE_SCENE).render(aovs=["CryptoObject"])
    assert image["CryptoObject"].shape == (36, 48, 12), "three RGBA layers: ID, coverage × 2 ranks each"


def test_cryptomatte_manifest_is_the_specifications():
    # The Cryptomatte specification's example manifest gives "bunny" the ID 13851a76.
    stamps = limner.cryptomatte_metadata("CryptoObject", ["bunny"])
    keys = sorted(stamps)
    assert [key.split("/")[2] for key in keys] == ["conversion", "hash", "manifest", "name"]
    prefix = keys[0].rsplit("/", 1)[0] + "/"
    assert stamps[prefix + "manifest"] == '{"bunny":"13851a76"}'
    assert stamps[prefix + "hash"] == "MurmurHash3_32" and stamps[prefix + "name"] == "CryptoObject"
    scene = dict(SPHERE_SCENE, objects=[dict(SPHERE_SCENE["objects"][0], name="bunny")])
    image = limner.Scene(scene).render(aovs=["CryptoObject"])
    assert {k: v for k, v in image.metadata.items() if k.startswith("cryptomatte/")} == stamps, \
        "the image's manifest is the one the function gives"

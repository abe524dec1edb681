#!/usr/bin/env python3
"""Writes the glTF models of tests/data/models/ that show the shading of the model renderer, one
feature each, as the Khronos sample models do (docs/model-rendering.md shows them rendered):

  spheres.glb   5 x 5 spheres: metallicFactor 0 .. 1 bottom to top, roughnessFactor 0 .. 1 left
                to right, one base colour (the metal-rough grid of every PBR viewer)
  features.glb  a row of quads: emissive text with KHR_materials_emissive_strength, a normal
                texture without tangents (generated), KHR_texture_transform on an arrow, an
                arrow read through TEXCOORD_1, a NEAREST-filtered checker, an occlusion texture
  lights.glb    a floor lit only by KHR_lights_punctual: a red point light with a range, a green
                spot light (inner 10 deg, outer 25 deg), a dim blue directional light
  shadows.glb   a sphere and a post for --stage: a warm point light and a cool spot light cast
                their shadows (cube and perspective maps), a dim directional light from above

Standard library only (it imports the helpers of make_models.py); the output is committed.
Run from anywhere: python3 tests/data/make_pbr_models.py
"""
import math
import os
import struct
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from make_models import FLOAT, UINT, MODELS, Gltf, png_rgba, write  # noqa: E402


def sphere(rows=24, cols=48, radius=0.4):
    """Positions, normals, texcoords and indices of a UV sphere (counter-clockwise outside)."""
    p, n, uv, idx = [], [], [], []
    for r in range(rows + 1):
        theta = math.pi * r / rows
        for c in range(cols + 1):
            phi = 2 * math.pi * c / cols
            d = (math.sin(theta) * math.sin(phi), math.cos(theta), math.sin(theta) * math.cos(phi))
            n.append(d)
            p.append(tuple(radius * x for x in d))
            uv.append((c / cols, r / rows))
    for r in range(rows):
        for c in range(cols):
            a, b = r * (cols + 1) + c, (r + 1) * (cols + 1) + c
            idx += [a, b, a + 1, a + 1, b, b + 1]
    return p, n, uv, idx


def quad_mesh(g, size=1.0):
    """A quad in the xy plane facing +z, uv (0,0) top left; TEXCOORD_1 is uv turned 90 deg."""
    h = size / 2
    pos = [(-h, -h, 0), (h, -h, 0), (h, h, 0), (-h, h, 0)]
    uv0 = [(0, 1), (1, 1), (1, 0), (0, 0)]
    uv1 = [(1 - v, u) for (u, v) in uv0]
    return {"POSITION": g.accessor("VEC3", FLOAT, pos),
            "NORMAL": g.accessor("VEC3", FLOAT, [(0, 0, 1)] * 4),
            "TEXCOORD_0": g.accessor("VEC2", FLOAT, uv0),
            "TEXCOORD_1": g.accessor("VEC2", FLOAT, uv1)}, g.accessor("SCALAR", UINT, [0, 1, 2, 0, 2, 3])


def add_image(g, png, sampler=None):
    view = g.view(png)
    g.doc.setdefault("images", []).append({"bufferView": view, "mimeType": "image/png"})
    texture = {"source": len(g.doc["images"]) - 1}
    if sampler is not None:
        g.doc.setdefault("samplers", []).append(sampler)
        texture["sampler"] = len(g.doc["samplers"]) - 1
    g.doc.setdefault("textures", []).append(texture)
    return len(g.doc["textures"]) - 1


def spheres():
    g = Gltf()
    p, n, uv, idx = sphere()
    attributes = {"POSITION": g.accessor("VEC3", FLOAT, p), "NORMAL": g.accessor("VEC3", FLOAT, n),
                  "TEXCOORD_0": g.accessor("VEC2", FLOAT, uv)}
    indices = g.accessor("SCALAR", UINT, idx)
    g.doc.update(materials=[], meshes=[], nodes=[], scenes=[{"nodes": []}], scene=0)
    for m in range(5):
        for r in range(5):
            g.doc["materials"].append({
                "name": "metallic %.2f roughness %.2f" % (m / 4, r / 4),
                "pbrMetallicRoughness": {"baseColorFactor": [0.95, 0.64, 0.54, 1.0],
                                         "metallicFactor": m / 4, "roughnessFactor": r / 4}})
            g.doc["meshes"].append({"primitives": [{"attributes": attributes, "indices": indices,
                                                    "material": len(g.doc["materials"]) - 1}]})
            g.doc["nodes"].append({"mesh": len(g.doc["meshes"]) - 1, "translation": [r - 2.0, m - 2.0, 0.0]})
            g.doc["scenes"][0]["nodes"].append(len(g.doc["nodes"]) - 1)
    write(os.path.join(MODELS, "spheres.glb"), g.glb())


def glyphs(text, scale):
    """A crude 3x5 bitmap font, enough for a word; returns rows of 0/1 (top first)."""
    font = {"G": ["111", "100", "101", "101", "111"], "L": ["100", "100", "100", "100", "111"],
            "O": ["111", "101", "101", "101", "111"], "W": ["101", "101", "101", "111", "101"]}
    rows = []
    for y in range(5):
        row = []
        for ch in text:
            row += [int(b) for b in font[ch][y]] + [0]
        rows.append(row)
    big = []
    for row in rows:
        line = [v for v in row for _ in range(scale)]
        big += [line] * scale
    return big


def features():
    g = Gltf()
    g.doc.update(materials=[], meshes=[], nodes=[], scenes=[{"nodes": []}], scene=0,
                 extensionsUsed=["KHR_materials_emissive_strength", "KHR_texture_transform"])
    attributes, indices = quad_mesh(g)

    def add(material, x):
        g.doc["materials"].append(material)
        g.doc["meshes"].append({"primitives": [{"attributes": attributes, "indices": indices,
                                                "material": len(g.doc["materials"]) - 1}]})
        g.doc["nodes"].append({"mesh": len(g.doc["meshes"]) - 1, "translation": [x, 0.0, 0.0]})
        g.doc["scenes"][0]["nodes"].append(len(g.doc["nodes"]) - 1)

    # Emissive: the word GLOW, orange, 4x brighter than emissiveFactor alone allows.
    bits = glyphs("GLOW", 4)
    size = 64
    px = [[(0, 0, 0, 255)] * size for _ in range(size)]
    for y, row in enumerate(bits):
        for x, b in enumerate(row[:size]):
            if b:
                px[22 + y][2 + x] = (255, 255, 255, 255)
    glow = add_image(g, png_rgba(size, size, px))
    add({"name": "emissive x4", "emissiveTexture": {"index": glow}, "emissiveFactor": [1.0, 0.45, 0.1],
         "pbrMetallicRoughness": {"baseColorFactor": [0.05, 0.05, 0.05, 1], "metallicFactor": 0,
                                  "roughnessFactor": 0.6},
         "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 4.0}}}, -3.0)

    # Normal texture: a 4 x 4 grid of round bumps, h = cos^2 over each cell; no TANGENT attribute.
    size = 64
    px = []
    for y in range(size):
        row = []
        for x in range(size):
            u, v = (x + 0.5) / size * 4 % 1 - 0.5, (y + 0.5) / size * 4 % 1 - 0.5
            r = math.hypot(u, v)
            # dh/du in image space (v down); tangent-space +Y is up the image, hence -dh/dv.
            k = 6.0 * math.sin(2 * math.pi * r) if r < 0.5 else 0.0
            du, dv = (k * u / r, k * v / r) if r > 1e-6 else (0.0, 0.0)
            nx, ny, nz = -du * 0.15, dv * 0.15, 1.0
            length = math.sqrt(nx * nx + ny * ny + nz * nz)
            row.append(tuple(int(round((c / length * 0.5 + 0.5) * 255)) for c in (nx, ny, nz)) + (255,))
        px.append(row)
    bumps = add_image(g, png_rgba(size, size, px))
    add({"name": "normal texture", "normalTexture": {"index": bumps},
         "pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.8, 0.8, 1], "metallicFactor": 0.0,
                                  "roughnessFactor": 0.35}}, -1.8)

    # KHR_texture_transform: an arrow pointing up, turned 45 deg clockwise on the quad (the image
    # turns clockwise for a positive rotation), shrunk to the centre by scale 2 with an offset.
    size = 32
    px = [[(230, 230, 230, 255)] * size for _ in range(size)]
    for y in range(4, 28):
        half = max(0, (y - 4) // 2) if y < 16 else 3
        for x in range(16 - half - 1, 16 + half + 1):
            px[y][x] = (200, 30, 30, 255)
    arrow = add_image(g, png_rgba(size, size, px), {"wrapS": 33071, "wrapT": 33071})
    c, s = math.cos(math.pi / 4), math.sin(math.pi / 4)
    # Turn about the texture's centre: uv' = R (uv - 0.5) + 0.5 -> offset = 0.5 - R (0.5, 0.5)
    # with R = [c s; -s c] (rows), as the extension applies rotation then offset.
    ox, oy = 0.5 - (c * 0.5 + s * 0.5), 0.5 - (-s * 0.5 + c * 0.5)
    add({"name": "texture transform", "pbrMetallicRoughness": {
        "baseColorTexture": {"index": arrow, "extensions": {"KHR_texture_transform": {
            "rotation": math.pi / 4, "offset": [ox, oy]}}},
        "metallicFactor": 0.0, "roughnessFactor": 0.8}}, -0.6)

    # The same arrow through TEXCOORD_1, whose coordinates are TEXCOORD_0's turned by 90 deg:
    # the arrow points left (read through TEXCOORD_0 it would point up).
    add({"name": "TEXCOORD_1", "pbrMetallicRoughness": {
        "baseColorTexture": {"index": arrow, "texCoord": 1}, "metallicFactor": 0.0, "roughnessFactor": 0.8}}, 0.6)

    # NEAREST: a 4 x 4 checker magnified, sharp-edged.
    px = [[(40, 40, 40, 255) if (x + y) % 2 else (220, 220, 220, 255) for x in range(4)] for y in range(4)]
    checker = add_image(g, png_rgba(4, 4, px), {"magFilter": 9728, "minFilter": 9728})
    add({"name": "NEAREST", "pbrMetallicRoughness": {"baseColorTexture": {"index": checker},
                                                     "metallicFactor": 0.0, "roughnessFactor": 0.8}}, 1.8)

    # Occlusion: dark in a ring (R channel), strength 1, on a white rough surface.
    size = 32
    px = []
    for y in range(size):
        row = []
        for x in range(size):
            r = math.hypot((x + 0.5) / size - 0.5, (y + 0.5) / size - 0.5)
            a = int(round(255 * (0.15 if 0.25 < r < 0.4 else 1.0)))
            row.append((a, a, a, 255))
        px.append(row)
    occlusion = add_image(g, png_rgba(size, size, px))
    add({"name": "occlusion", "occlusionTexture": {"index": occlusion, "strength": 1.0},
         "pbrMetallicRoughness": {"baseColorFactor": [0.9, 0.9, 0.9, 1], "metallicFactor": 0.0,
                                  "roughnessFactor": 0.9}}, 3.0)
    write(os.path.join(MODELS, "features.glb"), g.glb())


def lights():
    g = Gltf()
    h = 3.0
    pos = [(-h, 0, h), (h, 0, h), (h, 0, -h), (-h, 0, -h)]
    attributes = {"POSITION": g.accessor("VEC3", FLOAT, pos),
                  "NORMAL": g.accessor("VEC3", FLOAT, [(0, 1, 0)] * 4)}
    indices = g.accessor("SCALAR", UINT, [0, 1, 2, 0, 2, 3])
    down = [-math.sqrt(0.5), 0, 0, math.sqrt(0.5)]  # -90 deg about +X: the node's -Z becomes -Y
    g.doc.update(
        extensionsUsed=["KHR_lights_punctual"],
        extensions={"KHR_lights_punctual": {"lights": [
            {"name": "red point", "type": "point", "color": [1, 0.2, 0.1], "intensity": 6, "range": 3.0},
            {"name": "green spot", "type": "spot", "color": [0.2, 1, 0.3], "intensity": 12,
             "spot": {"innerConeAngle": math.radians(10), "outerConeAngle": math.radians(25)}},
            {"name": "blue sky", "type": "directional", "color": [0.3, 0.4, 1.0], "intensity": 0.3}]}},
        materials=[{"name": "floor", "pbrMetallicRoughness": {"baseColorFactor": [0.9, 0.9, 0.9, 1],
                                                               "metallicFactor": 0, "roughnessFactor": 0.7}}],
        meshes=[{"name": "floor", "primitives": [{"attributes": attributes, "indices": indices, "material": 0}]}],
        nodes=[{"mesh": 0},
               {"name": "point", "translation": [-1.2, 0.6, 0.5],
                "extensions": {"KHR_lights_punctual": {"light": 0}}},
               {"name": "spot", "translation": [1.2, 2.0, -0.5], "rotation": down,
                "extensions": {"KHR_lights_punctual": {"light": 1}}},
               {"name": "sky", "rotation": down, "extensions": {"KHR_lights_punctual": {"light": 2}}}],
        scenes=[{"nodes": [0, 1, 2, 3]}], scene=0)
    write(os.path.join(MODELS, "lights.glb"), g.glb())


def box_mesh(g, lo, hi):
    """An axis-aligned box, flat normals, counter-clockwise from outside."""
    pos, nrm, idx = [], [], []
    for axis in range(3):
        for sign in (1, -1):
            n = [0, 0, 0]
            n[axis] = sign
            u, v = [0, 0, 0], [0, 0, 0]
            u[(axis + 1) % 3], v[(axis + 2) % 3] = 1, 1
            if sign < 0:
                u, v = v, u
            base = len(pos)
            for ku, kv in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
                pos.append(tuple((lo[i] + hi[i]) / 2 + (hi[i] - lo[i]) / 2 * (n[i] + ku * u[i] + kv * v[i])
                                 for i in range(3)))
                nrm.append(tuple(n))
            idx += [base + i for i in (0, 1, 2, 0, 2, 3)]
    return {"POSITION": g.accessor("VEC3", FLOAT, pos), "NORMAL": g.accessor("VEC3", FLOAT, nrm)}, \
        g.accessor("SCALAR", UINT, idx)


def towards(d):
    """The rotation (quaternion x, y, z, w) that turns the node's -Z into the unit direction d."""
    ax = (d[1], -d[0], 0.0)  # (0, 0, -1) x d
    s = math.hypot(ax[0], ax[1])
    angle = math.acos(max(-1.0, min(1.0, -d[2])))
    if s < 1e-9:
        return [0, 0, 0, 1]
    k = math.sin(angle / 2) / s
    return [ax[0] * k, ax[1] * k, ax[2] * k, math.cos(angle / 2)]


def shadows():
    g = Gltf()
    p, n, _, idx = sphere()
    ball = ({"POSITION": g.accessor("VEC3", FLOAT, p), "NORMAL": g.accessor("VEC3", FLOAT, n)},
            g.accessor("SCALAR", UINT, idx))
    post = box_mesh(g, (-0.08, 0.0, -0.08), (0.08, 1.2, 0.08))
    spot_pos = (1.6, 2.2, 1.2)
    aim = (0.3, 0.0, -0.2)
    d = [aim[i] - spot_pos[i] for i in range(3)]
    length = math.sqrt(sum(x * x for x in d))
    d = [x / length for x in d]
    down = [-math.sqrt(0.5), 0, 0, math.sqrt(0.5)]
    g.doc.update(
        extensionsUsed=["KHR_lights_punctual"],
        extensions={"KHR_lights_punctual": {"lights": [
            {"name": "warm point", "type": "point", "color": [1, 0.75, 0.5], "intensity": 5},
            {"name": "cool spot", "type": "spot", "color": [0.5, 0.8, 1], "intensity": 14,
             "spot": {"innerConeAngle": math.radians(20), "outerConeAngle": math.radians(32)}},
            {"name": "dim sky", "type": "directional", "color": [1, 1, 1], "intensity": 0.4}]}},
        materials=[{"name": "clay", "pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.8, 0.8, 1],
                                                              "metallicFactor": 0, "roughnessFactor": 0.6}}],
        meshes=[{"name": "ball", "primitives": [{"attributes": ball[0], "indices": ball[1], "material": 0}]},
                {"name": "post", "primitives": [{"attributes": post[0], "indices": post[1], "material": 0}]}],
        nodes=[{"mesh": 0, "translation": [0, 0.8, 0]},
               {"mesh": 1, "translation": [0.9, 0, -0.3]},
               {"name": "point", "translation": [-0.9, 1.6, 0.5],
                "extensions": {"KHR_lights_punctual": {"light": 0}}},
               {"name": "spot", "translation": list(spot_pos), "rotation": towards(d),
                "extensions": {"KHR_lights_punctual": {"light": 1}}},
               {"name": "sky", "rotation": down, "extensions": {"KHR_lights_punctual": {"light": 2}}}],
        scenes=[{"nodes": [0, 1, 2, 3, 4]}], scene=0)
    write(os.path.join(MODELS, "shadows.glb"), g.glb())


def main():
    spheres()
    features()
    lights()
    shadows()


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Writes the model files of tests/data/models/ (well-formed) and tests/data/bad/ (one defect
each) that tests/test_model_loading.cpp loads. Standard library only; the output is committed,
so the tests do not need Python. Run from anywhere: python3 tests/data/make_models.py

Every value the tests check is chosen here on purpose; the comments say what it exercises.
"""
import base64
import copy
import json
import math
import os
import struct
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
MODELS = os.path.join(HERE, "models")
BAD = os.path.join(HERE, "bad")

FLOAT, UBYTE, USHORT, UINT = 5126, 5121, 5123, 5125
POINTS, LINES, TRIANGLES, STRIP, FAN = 0, 1, 4, 5, 6


def write(path, data):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    mode = "wb" if isinstance(data, (bytes, bytearray)) else "w"
    with open(path, mode) as f:
        f.write(data)


def png_rgba(width, height, pixels):
    """A minimal RGBA8 PNG; pixels is a list of rows of (r, g, b, a)."""
    def chunk(kind, data):
        return (struct.pack(">I", len(data)) + kind + data +
                struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))
    raw = b"".join(b"\0" + bytes(c for px in row for c in px) for row in pixels)
    header = struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) +
            chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))


# Top row first: red, half-transparent green / blue, transparent white.
CHECKER = png_rgba(2, 2, [[(255, 0, 0, 255), (0, 255, 0, 128)],
                          [(0, 0, 255, 255), (255, 255, 255, 0)]])


class Gltf:
    """Builds a glTF document and its single binary buffer."""

    def __init__(self):
        self.bin = bytearray()
        self.doc = {"asset": {"version": "2.0", "generator": "rasterkit make_models.py"},
                    "bufferViews": [], "accessors": []}

    def view(self, data, stride=None):
        while len(self.bin) % 4:
            self.bin.append(0)
        view = {"buffer": 0, "byteOffset": len(self.bin), "byteLength": len(data)}
        if stride:
            view["byteStride"] = stride
        self.bin += data
        self.doc["bufferViews"].append(view)
        return len(self.doc["bufferViews"]) - 1

    def accessor(self, kind, component, values, normalized=False, view=None, offset=0,
                 count=None):
        """values: list of tuples (or scalars); packs them tightly unless view is given."""
        width = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4}[kind]
        code = {FLOAT: "f", UBYTE: "B", USHORT: "H", UINT: "I"}[component]
        flat = [v for e in values for v in (e if isinstance(e, tuple) else (e,))]
        if view is None:
            view = self.view(struct.pack("<%d%s" % (len(flat), code), *flat))
        accessor = {"bufferView": view, "componentType": component,
                    "count": count if count is not None else len(values), "type": kind}
        if offset:
            accessor["byteOffset"] = offset
        if normalized:
            accessor["normalized"] = True
        if kind == "VEC3" and component == FLOAT and all(math.isfinite(v) for v in flat):
            accessor["min"] = [min(e[i] for e in values) for i in range(3)]
            accessor["max"] = [max(e[i] for e in values) for i in range(3)]
        self.doc["accessors"].append(accessor)
        return len(self.doc["accessors"]) - 1

    def padded_bin(self):
        data = bytes(self.bin)
        return data + b"\0" * (-len(data) % 4)

    def embedded(self):
        doc = copy.deepcopy(self.doc)
        doc["buffers"] = [{"byteLength": len(self.bin), "uri": "data:application/octet-stream;"
                           "base64," + base64.b64encode(bytes(self.bin)).decode()}]
        return json.dumps(doc, indent=1)

    def external(self, bin_name):
        doc = copy.deepcopy(self.doc)
        doc["buffers"] = [{"byteLength": len(self.bin), "uri": bin_name}]
        return json.dumps(doc, indent=1)

    def glb(self):
        doc = copy.deepcopy(self.doc)
        doc["buffers"] = [{"byteLength": len(self.bin)}]
        text = json.dumps(doc, separators=(",", ":")).encode()
        text += b" " * (-len(text) % 4)  # glTF 2.0 §4.4.3.2: JSON padded with spaces
        payload = self.padded_bin()       # §4.4.3.3: BIN padded with zeros
        chunks = (struct.pack("<II", len(text), 0x4E4F534A) + text +
                  struct.pack("<II", len(payload), 0x004E4942) + payload)
        return struct.pack("<III", 0x46546C67, 2, 12 + len(chunks)) + chunks


def hierarchy():
    """hierarchy.gltf + hierarchy.bin: a two-level TRS hierarchy, cameras, lights, a textured
    material with an external PNG and sampler, a KHR_materials_volume material."""
    g = Gltf()
    positions = g.accessor("VEC3", FLOAT, [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)])
    normals = g.accessor("VEC3", FLOAT, [(0, 0, 1)] * 4)
    texcoords = g.accessor("VEC2", FLOAT, [(0, 1), (1, 1), (1, 0), (0, 0)])
    indices = g.accessor("SCALAR", USHORT, [0, 1, 2, 0, 2, 3])
    s45 = math.sqrt(0.5)
    g.doc.update({
        "extensionsUsed": ["KHR_lights_punctual", "KHR_materials_volume"],
        "meshes": [{"name": "Quad", "primitives": [{
            "attributes": {"POSITION": positions, "NORMAL": normals, "TEXCOORD_0": texcoords},
            "indices": indices, "material": 0}]}],
        "materials": [
            {"name": "Checker", "pbrMetallicRoughness": {
                "baseColorFactor": [1, 0.5, 0.25, 1], "baseColorTexture": {"index": 0}},
             "alphaMode": "MASK", "alphaCutoff": 0.3, "doubleSided": True},
            {"name": "Glass", "alphaMode": "BLEND", "extensions": {"KHR_materials_volume": {
                "thicknessFactor": 0.1, "attenuationColor": [0.5, 0.25, 1.0],
                "attenuationDistance": 2.0}}},
        ],
        "textures": [{"source": 0, "sampler": 0}],
        "samplers": [{"wrapS": 33071, "wrapT": 33648}],
        "images": [{"uri": "checker.png"}],
        "cameras": [
            {"name": "Lens", "type": "perspective",
             "perspective": {"yfov": 0.8, "aspectRatio": 1.5, "znear": 0.1, "zfar": 100}},
            {"type": "orthographic",
             "orthographic": {"xmag": 2, "ymag": 1, "znear": 0.01, "zfar": 50}},
        ],
        "extensions": {"KHR_lights_punctual": {"lights": [
            {"name": "Spot", "type": "spot", "color": [1, 0.5, 0.25], "intensity": 20,
             "range": 10, "spot": {"innerConeAngle": 0.2, "outerConeAngle": 0.6}},
            {"type": "directional", "intensity": 3},
        ]}},
        "nodes": [
            # world(Child) = T(10,0,0) R_z(90°) S(2) · T(0,1,0)
            {"name": "Parent", "translation": [10, 0, 0], "rotation": [0, 0, s45, s45],
             "scale": [2, 2, 2], "children": [1]},
            {"name": "Child", "translation": [0, 1, 0], "mesh": 0},
            {"name": "CameraNode", "camera": 0, "translation": [0, 0, 5]},
            {"name": "OrthoNode", "camera": 1},
            # rotation -90° about X turns the light's -Z into -Y
            {"name": "SpotNode", "translation": [0, 3, 0], "rotation": [-s45, 0, 0, s45],
             "extensions": {"KHR_lights_punctual": {"light": 0}}},
            {"name": "SunNode", "extensions": {"KHR_lights_punctual": {"light": 1}}},
        ],
        "scenes": [{"nodes": [0, 2, 3, 4, 5]}],
        "scene": 0,
    })
    write(os.path.join(MODELS, "hierarchy.gltf"), g.external("hierarchy.bin"))
    write(os.path.join(MODELS, "hierarchy.bin"), bytes(g.bin))
    write(os.path.join(MODELS, "checker.png"), CHECKER)


def primitives():
    """primitives.gltf, buffer embedded as a data: URI: strip, fan, u8/u16/u32 indices,
    normalized colours and texcoords, an interleaved (byteStride) view, a sparse accessor and
    a LINES primitive (a line mesh, not a triangle mesh)."""
    g = Gltf()
    # TRIANGLE_STRIP, not indexed: v0(0,0) v1(1,0) v2(0,1) v3(1,1) v4(0,2)
    strip_pos = g.accessor("VEC3", FLOAT, [(0, 0, 0), (1, 0, 0), (0, 1, 0), (1, 1, 0), (0, 2, 0)])
    strip_col = g.accessor("VEC3", USHORT, [(0, 65535, 32768)] * 5, normalized=True)
    # TRIANGLE_FAN through u8 indices [4, 0, 1, 2, 3]: vertex 4 is the centre.
    fan_pos = g.accessor("VEC3", FLOAT, [(1, 0, 0), (1, 1, 0), (0, 1, 0), (-1, 1, 0), (0, 0, 0)])
    fan_idx = g.accessor("SCALAR", UBYTE, [4, 0, 1, 2, 3])
    # Interleaved COLOR_0 (u8 x4) and TEXCOORD_0 (u8 x2 + 2 bytes padding), stride 8.
    texels = [(255, 0, 0, 255, 0, 255), (0, 255, 0, 255, 255, 255), (0, 0, 255, 255, 255, 0),
              (51, 102, 153, 204, 0, 0), (255, 255, 255, 0, 51, 102)]
    interleaved = b"".join(struct.pack("<6B2x", *t) for t in texels)
    view = g.view(interleaved, stride=8)
    fan_col = g.accessor("VEC4", UBYTE, [None] * 5, normalized=True, view=view)
    fan_uv = g.accessor("VEC2", UBYTE, [None] * 5, normalized=True, view=view, offset=4)
    # LINES and TRIANGLES with u32 indices and float colours.
    mixed_pos = g.accessor("VEC3", FLOAT, [(0, 0, 0), (0, 0, 1), (0, 1, 1)])
    mixed_col = g.accessor("VEC4", FLOAT, [(0.25, 0.5, 0.75, 1.0)] * 3)
    mixed_idx = g.accessor("SCALAR", UINT, [2, 1, 0])
    # Sparse POSITION without a bufferView: zeros, then elements 1 and 2 replaced.
    sparse_idx_view = g.view(struct.pack("<2B", 1, 2))
    sparse_val_view = g.view(struct.pack("<6f", 1, 0, 0, 0, 1, 0))
    g.doc["accessors"].append({
        "componentType": FLOAT, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0],
        "sparse": {"count": 2,
                   "indices": {"bufferView": sparse_idx_view, "componentType": UBYTE},
                   "values": {"bufferView": sparse_val_view}}})
    sparse_pos = len(g.doc["accessors"]) - 1
    g.doc.update({
        "meshes": [
            {"name": "Strip", "primitives": [{"attributes": {"POSITION": strip_pos,
                                                              "COLOR_0": strip_col},
                                               "mode": STRIP}]},
            {"name": "Fan", "primitives": [{"attributes": {"POSITION": fan_pos,
                                                            "COLOR_0": fan_col,
                                                            "TEXCOORD_0": fan_uv},
                                             "indices": fan_idx, "mode": FAN,
                                             "material": 0}]},
            {"name": "Mixed", "primitives": [
                {"attributes": {"POSITION": mixed_pos}, "mode": LINES},
                {"attributes": {"POSITION": mixed_pos, "COLOR_0": mixed_col},
                 "indices": mixed_idx}]},
            {"name": "Sparse", "primitives": [{"attributes": {"POSITION": sparse_pos}}]},
        ],
        "nodes": [
            # Column-major: scale 2, then translate (1, 2, 3).
            {"name": "StripNode", "mesh": 0,
             "matrix": [2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 1, 2, 3, 1]},
            {"name": "FanNode", "mesh": 1},
            {"name": "MixedNode", "mesh": 2},
            {"name": "SparseNode", "mesh": 3},
        ],
        # The base colour texture is a PNG in a data: URI.
        "materials": [{"name": "DataUri", "pbrMetallicRoughness": {
            "baseColorTexture": {"index": 0}}}],
        "textures": [{"source": 0}],
        "images": [{"uri": "data:image/png;base64," + base64.b64encode(CHECKER).decode()}],
        # No "scene": the loader falls back to scene 0 (glTF 2.0 §3.5.1).
        "scenes": [{"nodes": [0, 1, 2, 3]}],
    })
    write(os.path.join(MODELS, "primitives.gltf"), g.embedded())


def textured_glb():
    """textured.glb: a triangle whose PNG lives in the BIN chunk (image.bufferView), under a
    node with scale (1, 1, -1), which mirrors it (negative determinant, glTF 2.0 §3.7.4)."""
    g = Gltf()
    pos = g.accessor("VEC3", FLOAT, [(0, 0, 0), (1, 0, 0), (0, 1, 0)])
    uv = g.accessor("VEC2", FLOAT, [(0, 0), (1, 0), (0, 1)])
    idx = g.accessor("SCALAR", USHORT, [0, 1, 2])
    image_view = g.view(CHECKER)
    g.doc.update({
        "meshes": [{"name": "Triangle", "primitives": [{
            "attributes": {"POSITION": pos, "TEXCOORD_0": uv}, "indices": idx, "material": 0}]}],
        "materials": [{"name": "Embedded", "pbrMetallicRoughness": {
            "baseColorTexture": {"index": 0}}}],
        "textures": [{"source": 0}],
        "images": [{"bufferView": image_view, "mimeType": "image/png"}],
        "nodes": [{"name": "Mirror", "mesh": 0, "scale": [1, 1, -1]}],
        "scenes": [{"nodes": [0]}],
        "scene": 0,
    })
    glb = g.glb()
    write(os.path.join(MODELS, "textured.glb"), glb)
    return glb


def obj_files():
    """panel.obj + panel.mtl: quads and a pentagon (triangulated), two materials (one textured,
    one translucent), relative (negative) indices, corners that share v but not vt."""
    write(os.path.join(MODELS, "panel.obj"), """\
# rasterkit test model: two quads with different materials, then two triangles
mtllib panel.mtl
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
v 2 0 0
v 2 1 0
vt 0 0
vt 1 0
vt 1 1
vt 0 1
vt 0.25 0.75
vn 0 0 1
o Panel
usemtl Red
f 1/1/1 2/2/1 3/3/1 4/4/1
usemtl Glass
f -5/1/1 -2/2/1 -1/3/1 -4/4/1
o Shared
usemtl Red
f 1/1/1 2/2/1 3/3/1
f 1/5/1 3/3/1 4/4/1
l 1 2
o Pentagon
v 0 -2 0
v 1 -2 0
v 1.5 -1 0
v 0.5 -0.5 0
v -0.5 -1 0
f 7 8 9 10 11
""")
    write(os.path.join(MODELS, "panel.mtl"), """\
newmtl Red
Kd 1 0 0
map_Kd checker.png

newmtl Glass
Kd 0.5 0.5 1
d 0.25
""")


def base_triangle():
    """A valid one-triangle glTF used as the starting point of most bad files."""
    g = Gltf()
    pos = g.accessor("VEC3", FLOAT, [(0, 0, 0), (1, 0, 0), (0, 1, 0)])
    idx = g.accessor("SCALAR", USHORT, [0, 1, 2])
    g.doc.update({
        "meshes": [{"name": "Tri", "primitives": [{"attributes": {"POSITION": pos},
                                                    "indices": idx}]}],
        "nodes": [{"mesh": 0}],
        "scenes": [{"nodes": [0]}],
        "scene": 0,
    })
    return g


def bad_files(glb):
    def bad(name, text):
        write(os.path.join(BAD, name), text)

    bad("empty.gltf", "")
    bad("empty.obj", "")
    os.makedirs(os.path.join(BAD, "directory.gltf"), exist_ok=True)
    write(os.path.join(BAD, "directory.gltf", "README"),
          "A directory named like a model: load_model must refuse it.\n")
    bad("model.fbx", "Kaydara FBX Binary  (not really)\n")
    bad("truncated.glb", glb[:len(glb) // 2])
    bad("bad_magic.glb", b"glTX" + glb[4:])
    bad("malformed_json.gltf", '{"asset": {"version": "2.0"},, "nodes": []}\n')
    bad("wrong_types.gltf", '{"asset": {"version": "2.0"}, "accessors": 5}\n')

    g = base_triangle()
    g.doc["accessors"][0]["count"] = "three"
    bad("wrong_field_type.gltf", g.embedded())

    g = base_triangle()
    g.doc["asset"]["version"] = "1.0"
    bad("version_1.gltf", g.embedded())

    g = base_triangle()
    g.doc["extensionsUsed"] = g.doc["extensionsRequired"] = ["KHR_texture_basisu"]
    bad("required_extension.gltf", g.embedded())

    # Index 7 into a three-vertex primitive.
    g = Gltf()
    pos = g.accessor("VEC3", FLOAT, [(0, 0, 0), (1, 0, 0), (0, 1, 0)])
    idx = g.accessor("SCALAR", USHORT, [0, 1, 7])
    g.doc.update(base_triangle().doc | {"bufferViews": g.doc["bufferViews"],
                                        "accessors": g.doc["accessors"]})
    g.doc["meshes"][0]["primitives"][0]["indices"] = idx
    bad("index_out_of_range.gltf", g.embedded())

    # POSITION says 4 elements; its buffer view holds 3.
    g = base_triangle()
    g.doc["accessors"][0]["count"] = 4
    bad("accessor_past_end.gltf", g.embedded())

    # A buffer view that runs past the end of its buffer.
    g = base_triangle()
    g.doc["bufferViews"][1]["byteLength"] = 64
    bad("bufferview_past_buffer.gltf", g.embedded())

    # An accessor index that does not exist.
    g = base_triangle()
    g.doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = 9
    bad("bad_reference.gltf", g.embedded())

    # POSITION stored as unsigned shorts (needs KHR_mesh_quantization).
    g = Gltf()
    pos = g.accessor("VEC3", USHORT, [(0, 0, 0), (1, 0, 0), (0, 1, 0)])
    g.doc.update(base_triangle().doc | {"bufferViews": g.doc["bufferViews"],
                                        "accessors": g.doc["accessors"]})
    del g.doc["meshes"][0]["primitives"][0]["indices"]
    bad("wrong_component_type.gltf", g.embedded())

    g = base_triangle()
    bad("missing_bin.gltf", g.external("nowhere.bin"))

    g = base_triangle()
    bad("short_bin.gltf", g.external("short_bin.bin"))
    write(os.path.join(BAD, "short_bin.bin"), bytes(g.bin[:20]))

    for name, value in (("nan_position.gltf", float("nan")), ("inf_position.gltf", float("inf"))):
        g = Gltf()
        pos = g.accessor("VEC3", FLOAT, [(0, 0, 0), (1, value, 0), (0, 1, 0)])
        g.doc.update(base_triangle().doc | {"bufferViews": g.doc["bufferViews"],
                                            "accessors": g.doc["accessors"]})
        del g.doc["meshes"][0]["primitives"][0]["indices"]
        bad(name, g.embedded())

    g = base_triangle()
    g.doc["nodes"] = [{"children": [1]}, {"children": [2], "mesh": 0}, {"children": [0]}]
    g.doc["scenes"] = [{"nodes": [0]}]
    bad("recursive_nodes.gltf", g.embedded())

    g = base_triangle()
    g.doc["nodes"] = [{"mesh": 0, "children": [0]}]
    bad("self_child.gltf", g.embedded())

    g = base_triangle()
    g.doc["nodes"] = [{"children": [2]}, {"children": [2]}, {"mesh": 0}]
    g.doc["scenes"] = [{"nodes": [0, 1]}]
    bad("two_parents.gltf", g.embedded())

    g = base_triangle()  # its one primitive has no POSITION, so it draws nothing
    primitive = g.doc["meshes"][0]["primitives"][0]
    primitive["attributes"] = {"NORMAL": primitive["attributes"]["POSITION"]}
    bad("no_triangles.gltf", g.embedded())

    bad("bad_face_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n")
    bad("bad_number.obj", "v 0 0 0\nv 1 abc 0\nv 0 1 0\nf 1 2 3\n")
    bad("nan_vertex.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n")
    bad("short_face.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n")
    bad("zero_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n")
    bad("no_faces.obj", "# only vertices\nv 0 0 0\nv 1 0 0\nv 0 1 0\n")


def main():
    hierarchy()
    primitives()
    glb = textured_glb()
    obj_files()
    bad_files(glb)


if __name__ == "__main__":
    main()

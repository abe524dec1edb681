#!/usr/bin/env python3
"""Writes tests/data/third_party/: small hand-made files shaped like the third-party files that
issue reports came from (exporter-style OBJ/MTL, a keyhole ring face, glTF files that use what
rasterkit does not support). Standard library only; the output is committed. Run from anywhere:
python3 tests/data/make_third_party.py

The tests that read them: tests/test_obj_files.cpp and tests/cli/third_party.sh.
"""
import json
import math
import os

from make_models import png_rgba, write

HERE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "third_party")


def png(width, pixels):
    return png_rgba(width, len(pixels) // width, [pixels[i:i + width] for i in range(0, len(pixels), width)])


def out(name, data):
    write(os.path.join(HERE, name), data)


def quad_obj(mtllib, material):
    # A unit quad in the xy plane facing +z, with texture coordinates and a normal, as exporters
    # write them (Blender's header comment, an o line, s off).
    return (f"# Blender v2.79 OBJ File: ''\nmtllib {mtllib}\no Quad\n"
            "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\n"
            "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\n"
            f"usemtl {material}\ns off\nf 1/1/1 2/2/1 3/3/1 4/4/1\n")


def spider_like():
    # spider.obj's MTL shape: Ks 0, Kd 1 with a map_Kd, Ns and illum 2, 3ds Max style.
    out("white.png", png(2, [(255, 255, 255, 255)] * 4))
    out("skin.mtl", "# 3ds Max Wavefront OBJ Exporter v0.97b\n\nnewmtl Skin\n\tNs 10.0000\n\tNi 1.5000\n"
        "\td 1.0000\n\tTr 0.0000\n\tTf 1.0000 1.0000 1.0000\n\tillum 2\n\tKa 0.5880 0.5880 0.5880\n"
        "\tKd 1.0000 1.0000 1.0000\n\tKs 0.0000 0.0000 0.0000\n\tKe 0.0000 0.0000 0.0000\n\tmap_Kd white.png\n")
    out("skin.obj", quad_obj("skin.mtl", "Skin"))


def pbr_mtl():
    # The PBR extension of MTL (Pr, Pm, Ps, map_Pr, map_Pm, norm), a Tr-only transparency, Ke,
    # and a Blender-style material with Ns and a map_Bump normal map at -bm 0.5.
    out("normal.png", png(2, [(128, 128, 255, 255)] * 4))
    out("rough.png", png(2, [(64, 64, 64, 255), (128, 128, 128, 255),
                                     (192, 192, 192, 255), (255, 255, 255, 255)]))
    out("metal.png", png(1, [(200, 200, 200, 255)]))
    out("height.png", png(2, [(0, 0, 0, 255), (90, 90, 90, 255), (180, 180, 180, 255), (255, 255, 255, 255)]))
    out("pbr.mtl", "# Blender MTL File: 'pbr.blend'\n# Material Count: 3\n\n"
        "newmtl Brushed\nKd 0.8 0.7 0.6\nKs 0.25 0.25 0.25\nKe 0.1 0.2 0.3\nTr 0.25\n"
        "Pr 0.35\nPm 1.0\nPs 0.5\nnorm normal.png\nmap_Pr rough.png\nmap_Pm metal.png\n\n"
        "newmtl Bumpy\nNs 250.000000\nKa 1.000000 1.000000 1.000000\nKd 0.5 0.5 0.5\n"
        "Ks 0.500000 0.500000 0.500000\nKe 0.000000 0.000000 0.000000\nNi 1.450000\nd 1.000000\n"
        "illum 2\nmap_Bump -bm 0.5 normal.png\n\n"
        "newmtl Heightmap\nKd 1 1 1\nbump height.png\n")
    out("pbr.obj", quad_obj("pbr.mtl", "Brushed").replace(
        "s off\n", "s off\n") + "usemtl Bumpy\nf 1/1/1 2/2/1 3/3/1\nusemtl Heightmap\nf 1/1/1 3/3/1 4/4/1\n")


def ring():
    # assimp's concave_polygon.obj shape: one 66-corner face, a ring of radius 1 around a hole of
    # radius 0.5, joined by a bridge edge traversed twice: the outer circle counter-clockwise
    # (32 corners, back to its first), over the bridge to the inner circle, round it clockwise
    # (back to its first) and over the bridge again to close the face. Facing +z.
    outer = [(math.cos(2 * math.pi * k / 32), math.sin(2 * math.pi * k / 32)) for k in range(32)]
    inner = [(0.5 * x, 0.5 * y) for x, y in outer]
    lines = ["# a ring face with a bridge edge (keyhole polygon)"]
    lines += [f"v {x:.6f} {y:.6f} 0" for x, y in outer + inner]
    corners = list(range(1, 33)) + [1] + [33] + [33 + k for k in range(31, 0, -1)] + [33]
    assert len(corners) == 66
    lines.append("f " + " ".join(map(str, corners)))
    out("ring.obj", "\n".join(lines) + "\n")


def triangle_gltf(extra=None, primitive_extra=None, with_texcoords=True):
    import base64
    import struct
    positions = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)
    texcoords = struct.pack("<6f", 0, 1, 1, 1, 0, 0)
    data = positions + (texcoords if with_texcoords else b"")
    uri = "data:application/octet-stream;base64," + base64.b64encode(data).decode()
    attributes = {"POSITION": 0}
    accessors = [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                  "min": [0, 0, 0], "max": [1, 1, 0]}]
    views = [{"buffer": 0, "byteLength": 36}]
    if with_texcoords:
        attributes["TEXCOORD_0"] = 1
        accessors.append({"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC2"})
        views.append({"buffer": 0, "byteOffset": 36, "byteLength": 24})
    primitive = {"attributes": attributes}
    primitive.update(primitive_extra or {})
    doc = {"asset": {"version": "2.0", "generator": "hand-made"},
           "buffers": [{"uri": uri, "byteLength": len(data)}], "bufferViews": views, "accessors": accessors,
           "meshes": [{"primitives": [primitive]}], "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}], "scene": 0}
    doc.update(extra or {})
    return json.dumps(doc, indent=1)


def gltf_files():
    # A Draco-compressed primitive as exporters write it: no bufferView on the accessors, the
    # data in the extension's bufferView, the extension required.
    draco = json.loads(triangle_gltf())
    draco["extensionsUsed"] = draco["extensionsRequired"] = ["KHR_draco_mesh_compression"]
    for a in draco["accessors"]:
        del a["bufferView"]
    draco["meshes"][0]["primitives"][0]["extensions"] = {
        "KHR_draco_mesh_compression": {"bufferView": 0, "attributes": {"POSITION": 0, "TEXCOORD_0": 1}}}
    out("draco.gltf", json.dumps(draco, indent=1))
    # The same, the extension only used: then the file must keep uncompressed data, which it lacks.
    del draco["extensionsRequired"]
    out("draco_used.gltf", json.dumps(draco, indent=1))
    # glTF 1.0 (2015) as COLLADA2GLTF wrote it: objects keyed by name, and (in early files such as
    # this) no asset object at all; gltf1_versioned.gltf has one with version "1.0".
    gltf1 = {
        "buffers": {"box": {"uri": "box.bin", "byteLength": 840, "type": "arraybuffer"}},
        "meshes": {"Geometry-mesh002": {"primitives": [{"attributes": {"POSITION": "accessor_20"},
                                                         "indices": "accessor_16", "material": "Effect-Red",
                                                         "mode": 4}]}},
        "scene": "defaultScene", "scenes": {"defaultScene": {"nodes": ["node_1"]}}}
    out("gltf1.gltf", json.dumps(gltf1, indent=1))
    gltf1["asset"] = {"version": "1.0", "generator": "collada2gltf@042d7d2"}
    out("gltf1_versioned.gltf", json.dumps(gltf1, indent=1))
    # glTF 1.0's binary container (KHR_binary_glTF): magic, version 1, length, content length and
    # format 0 (JSON), then the JSON.
    import struct
    content = json.dumps(gltf1).encode()
    out("gltf1.glb", b"glTF" + struct.pack("<IIII", 1, 20 + len(content), len(content), 0) + content)
    # A textured material on a primitive without TEXCOORD_0.
    textured = json.loads(triangle_gltf(with_texcoords=False))
    textured["images"] = [{"uri": "white.png"}]
    textured["textures"] = [{"source": 0}]
    textured["materials"] = [{"name": "Painted", "pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}]
    textured["meshes"][0]["primitives"][0]["material"] = 0
    out("no_texcoords.gltf", json.dumps(textured, indent=1))


def back_facing():
    # The only triangle is clockwise seen from the default camera (+z): culled, one-sided.
    out("back_facing.obj", "# one triangle, wound clockwise towards +z\nv 0 0 0\nv 0 1 0\nv 1 0 0\nf 1 2 3\n")


def octahedron():
    # A low-poly solid without vn lines, as many OBJ exports are: flat unless --smooth-normals.
    out("octahedron.obj", "# an octahedron without normals\n"
        "v 1 0 0\nv -1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nv 0 0 -1\n"
        "f 1 3 5\nf 3 2 5\nf 2 4 5\nf 4 1 5\nf 3 1 6\nf 2 3 6\nf 4 2 6\nf 1 4 6\n")


def main():
    spider_like()
    pbr_mtl()
    ring()
    gltf_files()
    back_facing()
    octahedron()


if __name__ == "__main__":
    main()

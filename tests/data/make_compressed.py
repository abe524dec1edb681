#!/usr/bin/env python3
"""Writes tests/data/compressed/: one mesh, a UV sphere with normals and texture coordinates, as
the files that compressing tools make of it, and its uncompressed twin:
  sphere.glb              the twin: plain accessors (float POSITION, NORMAL, TEXCOORD_0);
  sphere.obj              the same mesh as the OBJ the compressors read;
  sphere_draco.glb        KHR_draco_mesh_compression, encoded losslessly (draco_encoder -qp 0 -qt 0 -qn 0);
  sphere_draco_q.glb      the same with Draco's default quantization (11-bit positions);
  sphere_draco_bad.glb    the Draco stream cut to half its length (a corrupt payload);
  sphere_meshopt.glb      EXT_meshopt_compression, written by gltfpack (-c -noq) from sphere.glb;
  sphere_meshopt_q.glb    gltfpack's default (-c): meshopt with KHR_mesh_quantization (14-bit positions);
  sphere_meshopt_bad.glb  its first compressed buffer view's bytes overwritten (a corrupt payload).
Needs Debian's draco (draco_encoder, draco_decoder) and gltfpack; the output is committed, so
the tests do not need them. Run from anywhere: python3 tests/data/make_compressed.py

The tests that read them: tests/test_compressed_meshes.cpp and tests/cli/third_party.sh.
"""
import json
import math
import os
import struct
import subprocess
import tempfile

from make_models import FLOAT, USHORT, Gltf, write

HERE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "compressed")
SLICES, STACKS = 12, 8


def sphere():
    """Positions, normals, texcoords (OBJ's bottom-left v) and faces as corner index triples."""
    positions, texcoords = [], []
    for j in range(STACKS + 1):
        theta = math.pi * j / STACKS
        for i in range(SLICES + 1):
            phi = 2 * math.pi * i / SLICES
            positions.append((round(math.sin(theta) * math.cos(phi), 6), round(math.cos(theta), 6),
                              round(-math.sin(theta) * math.sin(phi), 6)))
            texcoords.append((round(i / SLICES, 6), round(1 - j / STACKS, 6)))
    faces = []
    for j in range(STACKS):
        for i in range(SLICES):
            a, b = j * (SLICES + 1) + i, (j + 1) * (SLICES + 1) + i
            if j > 0:
                faces.append((a, b, a + 1))
            if j < STACKS - 1:
                faces.append((a + 1, b, b + 1))
    return positions, texcoords, faces


def obj_text(positions, texcoords, faces):
    lines = ["# UV sphere, unit radius"]
    lines += ["v %g %g %g" % p for p in positions]
    lines += ["vt %g %g" % t for t in texcoords]
    lines += ["vn %g %g %g" % p for p in positions]
    lines += ["f " + " ".join("%d/%d/%d" % (k + 1, k + 1, k + 1) for k in f) for f in faces]
    return "\n".join(lines) + "\n"


def twin(positions, texcoords, faces):
    g = Gltf()
    uv = [(u, 1 - v) for u, v in texcoords]  # glTF's top-left origin
    attributes = {"POSITION": g.accessor("VEC3", FLOAT, positions), "NORMAL": g.accessor("VEC3", FLOAT, positions),
                  "TEXCOORD_0": g.accessor("VEC2", FLOAT, uv)}
    indices = g.accessor("SCALAR", USHORT, [k for f in faces for k in f])
    g.doc["materials"] = [{"name": "orange", "pbrMetallicRoughness": {"baseColorFactor": [1, 0.5, 0.1, 1],
                                                                      "metallicFactor": 0, "roughnessFactor": 0.5}}]
    g.doc["meshes"] = [{"name": "sphere", "primitives": [{"attributes": attributes, "indices": indices,
                                                          "material": 0}]}]
    g.doc["nodes"] = [{"mesh": 0, "name": "sphere"}]
    g.doc["scenes"] = [{"nodes": [0]}]
    g.doc["scene"] = 0
    return g


def points_of(drc, work):
    """The number of points Draco decodes the stream to: draco_decoder writes them as a PLY."""
    ply = os.path.join(work, "decoded.ply")
    subprocess.run(["draco_decoder", "-i", drc, "-o", ply], check=True, stdout=subprocess.DEVNULL)
    with open(ply, "rb") as f:
        for line in f:
            if line.startswith(b"element vertex"):
                return int(line.split()[2])
    raise RuntimeError("no vertex count in " + ply)


def draco_glb(g_twin, drc_bytes, points, faces):
    """The twin's document with its primitive Draco-compressed, as gltf-pipeline writes it: the
    accessors keep type and count but lose their bufferView; one buffer view holds the stream.
    Draco's OBJ reader numbers the attributes POSITION 0, TEX_COORD 1, NORMAL 2."""
    g = Gltf()
    g.doc = json.loads(json.dumps(g_twin.doc))
    g.doc["bufferViews"] = []
    g.view(drc_bytes)
    for accessor in g.doc["accessors"]:
        del accessor["bufferView"]
        accessor["count"] = points
    g.doc["accessors"][3]["count"] = 3 * len(faces)
    primitive = g.doc["meshes"][0]["primitives"][0]
    primitive["extensions"] = {"KHR_draco_mesh_compression": {
        "bufferView": 0, "attributes": {"POSITION": 0, "TEXCOORD_0": 1, "NORMAL": 2}}}
    g.doc["extensionsUsed"] = g.doc["extensionsRequired"] = ["KHR_draco_mesh_compression"]
    return g.glb()


def glb_chunks(data):
    """(json document, bin bytes) of a GLB."""
    json_length = struct.unpack_from("<I", data, 12)[0]
    doc = json.loads(data[20:20 + json_length])
    bin_start = 20 + json_length
    bin_length = struct.unpack_from("<I", data, bin_start)[0]
    return doc, bytearray(data[bin_start + 8:bin_start + 8 + bin_length])


def main():
    positions, texcoords, faces = sphere()
    g = twin(positions, texcoords, faces)
    write(os.path.join(HERE, "sphere.glb"), g.glb())
    write(os.path.join(HERE, "sphere.obj"), obj_text(positions, texcoords, faces))
    with tempfile.TemporaryDirectory() as work:
        obj = os.path.join(HERE, "sphere.obj")
        for name, options in (("sphere_draco.glb", ["-qp", "0", "-qt", "0", "-qn", "0"]), ("sphere_draco_q.glb", [])):
            drc = os.path.join(work, "sphere.drc")
            subprocess.run(["draco_encoder", "-i", obj, "-o", drc] + options, check=True, stdout=subprocess.DEVNULL)
            with open(drc, "rb") as f:
                stream = f.read()
            write(os.path.join(HERE, name), draco_glb(g, stream, points_of(drc, work), faces))
            if name == "sphere_draco.glb":
                write(os.path.join(HERE, "sphere_draco_bad.glb"),
                      draco_glb(g, stream[:len(stream) // 2], points_of(drc, work), faces))
        meshopt = os.path.join(HERE, "sphere_meshopt.glb")
        subprocess.run(["gltfpack", "-i", os.path.join(HERE, "sphere.glb"), "-o", meshopt, "-c", "-noq"], check=True,
                       stdout=subprocess.DEVNULL)
        subprocess.run(["gltfpack", "-i", os.path.join(HERE, "sphere.glb"), "-o",
                        os.path.join(HERE, "sphere_meshopt_q.glb"), "-c"], check=True, stdout=subprocess.DEVNULL)
        with open(meshopt, "rb") as f:
            data = bytearray(f.read())
        doc, payload = glb_chunks(bytes(data))
        compressed = next(v["extensions"]["EXT_meshopt_compression"] for v in doc["bufferViews"]
                          if "EXT_meshopt_compression" in v.get("extensions", {}))
        start = 20 + struct.unpack_from("<I", data, 12)[0] + 8 + compressed.get("byteOffset", 0)
        for k in range(1, min(compressed["byteLength"], 64)):  # keep the header byte, ruin the rest
            data[start + k] = 0xFF
        write(os.path.join(HERE, "sphere_meshopt_bad.glb"), bytes(data))


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Writes tests/data/animated/: glTF files shaped like Khronos' sample models for animation and for
point and line primitives. Standard library only; the output is committed. Run from anywhere:
python3 tests/data/make_animated.py

  animated_triangle.gltf   AnimatedTriangle's shape: a triangle whose node turns about +Z by a
                           LINEAR rotation sampler (keys every 0.25 s: 0°, 90°, 180°, 270°, 360°);
  interpolation.gltf       InterpolationTest's shape: three nodes, one per interpolation (STEP
                           translation, LINEAR scale, CUBICSPLINE translation with tangents);
  interpolation_at_1.gltf  the same nodes without animation, posed as interpolation.gltf is at
                           t = 1 s (a keyframe): the twin a frame at that time must equal;
  lines.gltf               one primitive per mode POINTS, LINES, LINE_LOOP, LINE_STRIP in the
                           z = 0 plane, each in its own colour, and a red quad at z = 0.5 in front
                           of part of them.

The tests that read them: tests/test_model_animation.cpp, tests/test_model_lines.cpp.
"""
import json
import math
import os

from make_models import FLOAT, USHORT, Gltf, write

HERE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "animated")
LINEAR, STEP, CUBIC = "LINEAR", "STEP", "CUBICSPLINE"


def triangle_mesh(g, material=None):
    position = g.accessor("VEC3", FLOAT, [(0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0)])
    primitive = {"attributes": {"POSITION": position}}
    if material is not None:
        primitive["material"] = material
    g.doc.setdefault("meshes", []).append({"primitives": [primitive]})
    return len(g.doc["meshes"]) - 1


def animate(g, name, channels):
    """channels: (node, path, interpolation, times, values as tuples)."""
    animation = {"name": name, "channels": [], "samplers": []}
    for node, path, interpolation, times, values in channels:
        kind = "VEC4" if path == "rotation" else "VEC3"
        animation["samplers"].append({"input": g.accessor("SCALAR", FLOAT, times),
                                      "output": g.accessor(kind, FLOAT, values),
                                      "interpolation": interpolation})
        animation["channels"].append({"sampler": len(animation["samplers"]) - 1,
                                      "target": {"node": node, "path": path}})
    g.doc.setdefault("animations", []).append(animation)


def finish(g, nodes):
    g.doc["nodes"] = nodes
    g.doc["scenes"] = [{"nodes": list(range(len(nodes)))}]
    g.doc["scene"] = 0
    return g.embedded()


def animated_triangle():
    g = Gltf()
    mesh = triangle_mesh(g)
    quarter = [(0.0, 0.0, math.sin(a / 2), math.cos(a / 2)) for a in (0, math.pi / 2, math.pi, 1.5 * math.pi,
                                                                     2 * math.pi)]
    animate(g, "spin", [(0, "rotation", LINEAR, [0.0, 0.25, 0.5, 0.75, 1.0], quarter)])
    write(os.path.join(HERE, "animated_triangle.gltf"), finish(g, [{"mesh": 0, "rotation": [0, 0, 0, 1]}]))


# InterpolationTest's keys. CUBICSPLINE keys: (in-tangent, value, out-tangent) per time.
STEP_KEYS = ([0.0, 1.0, 2.0], [(-2.0, 0.0, 0.0), (-2.0, 1.0, 0.0), (-2.0, 2.0, 0.0)])
LINEAR_KEYS = ([0.0, 1.0, 2.0], [(1.0, 1.0, 1.0), (2.0, 0.5, 1.0), (1.0, 1.0, 1.0)])
CUBIC_KEYS = ([0.0, 1.0, 2.0], [(0.0, 0.0, 0.0), (2.0, 0.0, 0.0), (0.0, 3.0, 0.0),
                                (0.0, -3.0, 0.0), (2.0, 1.0, 0.0), (0.0, 0.0, 0.0),
                                (0.0, 0.0, 0.0), (2.0, 0.0, 0.0), (0.0, 0.0, 0.0)])


def interpolation():
    g = Gltf()
    g.doc["materials"] = [{"pbrMetallicRoughness": {"baseColorFactor": c, "metallicFactor": 0}}
                          for c in ([1, 0.2, 0.2, 1], [0.2, 1, 0.2, 1], [0.2, 0.2, 1, 1])]
    for m in range(3):
        triangle_mesh(g, m)
    animate(g, "interpolations", [(0, "translation", STEP) + STEP_KEYS, (1, "scale", LINEAR) + LINEAR_KEYS,
                                  (2, "translation", CUBIC) + CUBIC_KEYS])
    nodes = [{"mesh": 0, "name": "step", "translation": [-2, 0, 0]}, {"mesh": 1, "name": "linear",
             "translation": [0, 0, 0]}, {"mesh": 2, "name": "cubic", "translation": [2, 0, 0]}]
    write(os.path.join(HERE, "interpolation.gltf"), finish(g, nodes))

    twin = Gltf()
    twin.doc["materials"] = g.doc["materials"]
    for m in range(3):
        triangle_mesh(twin, m)
    posed = [{"mesh": 0, "name": "step", "translation": list(STEP_KEYS[1][1])},
             {"mesh": 1, "name": "linear", "scale": list(LINEAR_KEYS[1][1])},
             {"mesh": 2, "name": "cubic", "translation": list(CUBIC_KEYS[1][4])}]
    write(os.path.join(HERE, "interpolation_at_1.gltf"), finish(twin, posed))


def lines():
    g = Gltf()
    colors = ([1, 1, 0, 1], [0, 1, 1, 1], [1, 0, 1, 1], [1, 1, 1, 1], [1, 0, 0, 1])
    g.doc["materials"] = [{"pbrMetallicRoughness": {"baseColorFactor": c}, "extensions": {"KHR_materials_unlit": {}}}
                          for c in colors]
    g.doc["extensionsUsed"] = ["KHR_materials_unlit"]
    def primitive(mode, points, material, indices=None):
        p = {"attributes": {"POSITION": g.accessor("VEC3", FLOAT, points)}, "mode": mode, "material": material}
        if indices is not None:
            p["indices"] = g.accessor("SCALAR", USHORT, indices)
        return p
    # In a [0, 1]² frame seen by 100² pixels, every vertex at a pixel centre (k + ½)/100: points in
    # the bottom left, separate segments, a closed rectangle, a zigzag.
    prims = [primitive(0, [(0.105, 0.105, 0.0), (0.205, 0.105, 0.0), (0.305, 0.105, 0.0)], 0),
             primitive(1, [(0.105, 0.305, 0.0), (0.895, 0.305, 0.0), (0.105, 0.355, 0.0), (0.895, 0.355, 0.0)], 1),
             primitive(2, [(0.205, 0.505, 0.0), (0.805, 0.505, 0.0), (0.805, 0.705, 0.0), (0.205, 0.705, 0.0)], 2,
                       [0, 1, 2, 3]),
             primitive(3, [(0.105, 0.905, 0.0), (0.505, 0.805, 0.0), (0.905, 0.905, 0.0)], 3),
             # The quad in front (z = 0.5) of the rectangle's right part.
             {"attributes": {"POSITION": g.accessor("VEC3", FLOAT, [(0.605, 0.455, 0.5), (0.955, 0.455, 0.5),
                                                                     (0.955, 0.755, 0.5), (0.605, 0.755, 0.5)])},
              "indices": g.accessor("SCALAR", USHORT, [0, 1, 2, 0, 2, 3]), "material": 4}]
    g.doc["meshes"] = [{"name": "modes", "primitives": prims}]
    write(os.path.join(HERE, "lines.gltf"), finish(g, [{"mesh": 0}]))


if __name__ == "__main__":
    animated_triangle()
    interpolation()
    lines()

"""Loads an `afrohair export` folder into Blender (3.4 or later).

    blender -b --python tools/blender/import_afrohair.py -- EXPORT_DIR [--report OUT.json] [--save OUT.blend]

or, inside Blender, run this file from the Text Editor after setting EXPORT_DIR below, or
import it and call import_folder(path).

- meshes.glb (head, braids and twists, caps, accessories, shells) through Blender's own
  glTF importer, with its materials and node names; without it, the OBJ files.
- strands.hair (Cem Yuksel's format) as curves: hair curves (a Curves object) where this
  Blender can fill them from Python, else legacy poly curves, with per-point radius and a
  hair material of the file's colour.

With --report, writes what was imported as JSON (curves, points, each mesh's triangles),
which afrohair's tests compare with the export.
"""

import json
import os
import struct
import sys

import bpy

EXPORT_DIR = ""

HAS_SEGMENTS, HAS_POINTS, HAS_THICKNESS, HAS_TRANSPARENCY, HAS_COLOR = 1, 2, 4, 8, 16


def read_hair(path):
    """The strands of a .hair file: a list of point lists, per-point thickness, colour."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:4] != b"HAIR":
        raise ValueError(f"{path}: not a .hair file")
    count, points, flags, d_segments = struct.unpack_from("<4I", data, 4)
    d_thickness, d_transparency = struct.unpack_from("<2f", data, 20)
    d_color = struct.unpack_from("<3f", data, 28)
    at = 128
    if flags & HAS_SEGMENTS:
        segments = struct.unpack_from(f"<{count}H", data, at)
        at += 2 * count
    else:
        segments = [d_segments] * count
    xyz = struct.unpack_from(f"<{3 * points}f", data, at)
    at += 12 * points
    if flags & HAS_THICKNESS:
        thickness = struct.unpack_from(f"<{points}f", data, at)
        at += 4 * points
    else:
        thickness = [d_thickness] * points
    strands, first = [], 0
    for s in segments:
        n = s + 1
        strands.append((first, n))
        first += n
    return strands, xyz, thickness, d_color


def hair_material(color):
    m = bpy.data.materials.new("afrohair strands")
    m.use_nodes = True
    bsdf = m.node_tree.nodes.get("Principled BSDF")
    if bsdf is not None:
        bsdf.inputs["Base Color"].default_value = (*color, 1.0)
        bsdf.inputs["Roughness"].default_value = 0.45
    m.diffuse_color = (*color, 1.0)
    return m


def add_strands(path):
    strands, xyz, thickness, color = read_hair(path)
    # afrohair's +y up, +z to the face becomes Blender's +z up, -y to the face, as the
    # glTF and OBJ importers turn the meshes.
    xyz = [v for k in range(0, len(xyz), 3) for v in (xyz[k], -xyz[k + 2], xyz[k + 1])]
    material = hair_material(color)
    sizes = [n for _, n in strands]
    curves = None
    if hasattr(bpy.data, "hair_curves"):
        curves = bpy.data.hair_curves.new("afrohair strands")
        if not hasattr(curves, "add_curves"):
            bpy.data.hair_curves.remove(curves)
            curves = None
    if curves is not None:
        curves.add_curves(sizes)
        curves.position_data.foreach_set("vector", xyz)
        radius = curves.attributes.get("radius") or curves.attributes.new("radius", "FLOAT", "POINT")
        radius.data.foreach_set("value", [t / 2 for t in thickness])
        curves.materials.append(material)
        obj = bpy.data.objects.new("afrohair strands", curves)
        kind = "hair curves"
    else:
        cu = bpy.data.curves.new("afrohair strands", "CURVE")
        cu.dimensions = "3D"
        # Each point's radius scales the bevel, so a 1 m bevel makes tubes as thick as the
        # strands (four sides: strands are a fraction of a millimetre).
        cu.bevel_depth = 1.0
        cu.bevel_resolution = 0
        cu.fill_mode = "FULL"
        for first, n in strands:
            sp = cu.splines.new("POLY")
            sp.points.add(n - 1)
            co = []
            for k in range(first, first + n):
                co.extend((xyz[3 * k], xyz[3 * k + 1], xyz[3 * k + 2], 1.0))
            sp.points.foreach_set("co", co)
            sp.points.foreach_set("radius", [thickness[k] / 2 for k in range(first, first + n)])
        cu.materials.append(material)
        obj = bpy.data.objects.new("afrohair strands", cu)
        kind = "legacy poly curves"
    bpy.context.scene.collection.objects.link(obj)
    return {"kind": kind, "curves": len(strands), "points": len(xyz) // 3}


def import_folder(folder):
    """Imports one export folder; returns what was imported."""
    report = {"blender": bpy.app.version_string, "meshes": {}, "curves": 0, "points": 0}
    before = set(bpy.data.objects)
    glb = os.path.join(folder, "meshes.glb")
    if os.path.exists(glb):
        # SMOOTH: afrohair's normals are smooth, and Debian 12's Blender 3.4 fails in the
        # default NORMALS mode (its glTF importer uses np.bool, gone from numpy 1.24).
        bpy.ops.import_scene.gltf(filepath=glb, import_shading="SMOOTH")
    else:
        for name in ("head.obj", "braids.obj", "cap.obj", "accessories.obj"):
            p = os.path.join(folder, name)
            if os.path.exists(p):
                # The defaults turn OBJ's +y up into Blender's +z up, as glTF's importer does.
                bpy.ops.wm.obj_import(filepath=p)
    for obj in set(bpy.data.objects) - before:
        if obj.type == "MESH":
            tris = sum(len(p.vertices) - 2 for p in obj.data.polygons)
            report["meshes"][obj.name] = report["meshes"].get(obj.name, 0) + tris
    hair = os.path.join(folder, "strands.hair")
    if os.path.exists(hair):
        s = add_strands(hair)
        report.update(s)
    return report


def main():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    folder = argv[0] if argv else EXPORT_DIR
    if not folder:
        raise SystemExit("import_afrohair: give an export folder after --")
    report = import_folder(folder)
    if "--report" in argv:
        with open(argv[argv.index("--report") + 1], "w") as f:
            json.dump(report, f, indent=1)
    if "--save" in argv:
        bpy.ops.wm.save_as_mainfile(filepath=os.path.abspath(argv[argv.index("--save") + 1]))
    print("import_afrohair:", json.dumps({k: v for k, v in report.items() if k != "meshes"}),
          f"{len(report['meshes'])} meshes, {sum(report['meshes'].values())} triangles")


if __name__ == "__main__":
    main()

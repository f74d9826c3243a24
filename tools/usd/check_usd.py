"""Opens an afrohair USD export with usd-core (`pip install usd-core`), runs every USD
validator on it, and prints what it holds as JSON: each BasisCurves prim's curve, point
and width counts, each Mesh's faces and points, and its bound material.

    python3 tools/usd/check_usd.py EXPORT_DIR/hair.usda

Exits 1 if the stage does not open or a validator reports an error.
"""

import json
import sys

from pxr import Usd, UsdGeom, UsdShade, UsdValidation


def main():
    path = sys.argv[1]
    stage = Usd.Stage.Open(path)
    if stage is None:
        raise SystemExit(f"check_usd: {path} does not open")
    report = {
        "up_axis": str(UsdGeom.GetStageUpAxis(stage)),
        "meters_per_unit": UsdGeom.GetStageMetersPerUnit(stage),
        "curves": {},
        "meshes": {},
    }
    for prim in stage.Traverse():
        material = UsdShade.MaterialBindingAPI(prim).ComputeBoundMaterial()[0]
        bound = str(material.GetPath()) if material else None
        if prim.IsA(UsdGeom.BasisCurves):
            c = UsdGeom.BasisCurves(prim)
            counts = c.GetCurveVertexCountsAttr().Get()
            report["curves"][str(prim.GetPath())] = {
                "curves": len(counts),
                "points": len(c.GetPointsAttr().Get()),
                "counted_points": int(sum(counts)),
                "widths": len(c.GetWidthsAttr().Get()),
                "type": str(c.GetTypeAttr().Get()),
                "material": bound,
            }
        elif prim.IsA(UsdGeom.Mesh):
            m = UsdGeom.Mesh(prim)
            report["meshes"][str(prim.GetPath())] = {
                "faces": len(m.GetFaceVertexCountsAttr().Get()),
                "points": len(m.GetPointsAttr().Get()),
                "material": bound,
            }
    registry = UsdValidation.ValidationRegistry()
    context = UsdValidation.ValidationContext(registry.GetOrLoadAllValidators())
    issues = context.Validate(stage)
    report["issues"] = [f"{e.GetName()}: {e.GetMessage()}" for e in issues]
    json.dump(report, sys.stdout, indent=1)
    print()
    errors = [e for e in issues if e.GetType() == UsdValidation.ValidationErrorType.Error]
    if errors:
        raise SystemExit(1)


if __name__ == "__main__":
    main()

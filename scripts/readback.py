#!/usr/bin/env python3
"""Reads every exchange file that `examples/export_samples.rs` wrote with
other programs and checks it against OUTDIR/expected.json:

* STEP (STEPControl_Reader) and IGES (IGESControl_Reader) with OpenCASCADE
  (pip package cadquery-ocp-novtk, module OCP): face count, surface type
  Geom_BSplineSurface, degrees, poles, weights, knots and multiplicities
  (STEP bit-exact; IGES: the largest difference is printed and must be 0
  too), BRepCheck_Analyzer valid;
* IGES curves (entity 126): each a free edge whose Geom_BSplineCurve has
  our degree, poles, weights and knots bit for bit;
* STL: size 84 + 50 n (binary) and facet count (ASCII), read by
  OpenCASCADE's StlAPI_Reader as well;
* DXF with ezdxf: audit without errors, the layers, the CUT outline closed
  with the expected shoelace area and perimeter (relative 1e-12).

With `--unroll OUTDIR REPORT`, it checks the files of the `unroll` example
against its JSON report instead (the DXF outline against the report's).

One line per check; exit status 1 if any fails.

    python3 scripts/readback.py OUTDIR
    python3 scripts/readback.py --unroll OUTDIR REPORT.json
"""
import json
import math
import os
import struct
import sys

FAILED = []
PASSED = []


def check(name, ok, detail=""):
    print(f"[{'ok' if ok else 'FAIL'}] {name}{': ' + detail if detail else ''}")
    (PASSED if ok else FAILED).append(name)


def faces_of(shape):
    from OCP.TopAbs import TopAbs_FACE
    from OCP.TopExp import TopExp_Explorer
    from OCP.TopoDS import TopoDS

    out = []
    explorer = TopExp_Explorer(shape, TopAbs_FACE)
    while explorer.More():
        out.append(TopoDS.Face(explorer.Current()))
        explorer.Next()
    return out


def bspline_of(face):
    from OCP.BRep import BRep_Tool
    from OCP.GeomAbs import GeomAbs_BSplineSurface
    from OCP.GeomAdaptor import GeomAdaptor_Surface

    adaptor = GeomAdaptor_Surface(BRep_Tool.Surface_s(face))
    if adaptor.GetType() != GeomAbs_BSplineSurface:
        return None, adaptor.GetType()
    return adaptor.BSpline(), adaptor.GetType()


def compare_surface(label, bs, want):
    """Differences between OpenCASCADE's surface and the expected figures."""
    nu, nv = bs.NbUPoles(), bs.NbVPoles()
    shape_ok = (
        bs.UDegree() == want["degree_t"]
        and bs.VDegree() == want["degree_u"]
        and nu == len(want["poles"])
        and nv == len(want["poles"][0])
    )
    check(f"{label}: degrees ({bs.UDegree()}, {bs.VDegree()}) and {nu} x {nv} poles", shape_ok)
    if not shape_ok:
        return
    pole_diff = weight_diff = 0.0
    bits_equal = True
    for i in range(nu):
        for j in range(nv):
            p = bs.Pole(i + 1, j + 1)
            got = (p.X(), p.Y(), p.Z())
            exp = want["poles"][i][j]
            w = bs.Weight(i + 1, j + 1)
            pole_diff = max(pole_diff, max(abs(a - b) for a, b in zip(got, exp)))
            weight_diff = max(weight_diff, abs(w - want["weights"][i][j]))
            bits_equal &= all(a == b for a, b in zip(got, exp)) and w == want["weights"][i][j]
    knots_u = [bs.UKnot(k + 1) for k in range(bs.NbUKnots())]
    mults_u = [bs.UMultiplicity(k + 1) for k in range(bs.NbUKnots())]
    knots_v = [bs.VKnot(k + 1) for k in range(bs.NbVKnots())]
    mults_v = [bs.VMultiplicity(k + 1) for k in range(bs.NbVKnots())]
    knots_ok = (
        knots_u == want["knots_t"]
        and mults_u == want["mults_t"]
        and knots_v == want["knots_u"]
        and mults_v == want["mults_u"]
    )
    check(f"{label}: knots and multiplicities equal", knots_ok, f"t {knots_u} x {mults_u}, u {knots_v} x {mults_v}")
    check(
        f"{label}: poles and weights bit-exact",
        bits_equal,
        f"max |pole diff| {pole_diff:.3g}, max |weight diff| {weight_diff:.3g}, rational {bs.IsURational() or bs.IsVRational()}",
    )


def read_cad(path, kind):
    from OCP.IFSelect import IFSelect_RetDone

    if kind == "step":
        from OCP.STEPControl import STEPControl_Reader

        reader = STEPControl_Reader()
    else:
        from OCP.IGESControl import IGESControl_Reader

        reader = IGESControl_Reader()
    status = reader.ReadFile(path)
    check(f"{os.path.basename(path)}: read", status == IFSelect_RetDone, str(status))
    if status != IFSelect_RetDone:
        return None
    roots = reader.TransferRoots()
    check(f"{os.path.basename(path)}: roots transferred", roots > 0, f"{roots} root(s)")
    return reader.OneShape()


def check_cad(path, kind, surfaces):
    from OCP.BRepCheck import BRepCheck_Analyzer

    name = os.path.basename(path)
    shape = read_cad(path, kind)
    if shape is None:
        return
    faces = faces_of(shape)
    check(f"{name}: {len(faces)} face(s)", len(faces) == len(surfaces), f"expected {len(surfaces)}")
    analyzer = BRepCheck_Analyzer(shape)
    check(f"{name}: BRepCheck_Analyzer valid", analyzer.IsValid())
    for k, (face, want) in enumerate(zip(faces, surfaces)):
        bs, kind_of = bspline_of(face)
        check(f"{name} face {k}: Geom_BSplineSurface", bs is not None, str(kind_of))
        if bs is not None:
            compare_surface(f"{name} face {k}", bs, want)


def check_iges_curves(path, want):
    """An IGES file with surfaces and curves (entity 126): the faces, and
    each curve read as an edge outside the faces whose curve is a
    Geom_BSplineCurve with our degree, poles, weights, knots."""
    from OCP.BRep import BRep_Tool
    from OCP.GeomAbs import GeomAbs_BSplineCurve
    from OCP.GeomAdaptor import GeomAdaptor_Curve
    from OCP.TopAbs import TopAbs_EDGE, TopAbs_FACE
    from OCP.TopExp import TopExp_Explorer
    from OCP.TopoDS import TopoDS

    name = os.path.basename(path)
    shape = read_cad(path, "iges")
    if shape is None:
        return
    check(f"{name}: {len(faces_of(shape))} face(s)", len(faces_of(shape)) == want["faces"])
    edges = []
    explorer = TopExp_Explorer(shape, TopAbs_EDGE, TopAbs_FACE)
    while explorer.More():
        edges.append(TopoDS.Edge(explorer.Current()))
        explorer.Next()
    check(f"{name}: {len(edges)} free edge(s)", len(edges) == len(want["curves"]), f"expected {len(want['curves'])}")
    for k, (edge, w) in enumerate(zip(edges, want["curves"])):
        curve = BRep_Tool.Curve_s(edge, 0.0, 1.0)
        adaptor = GeomAdaptor_Curve(curve)
        ok = adaptor.GetType() == GeomAbs_BSplineCurve
        check(f"{name} curve {k}: Geom_BSplineCurve", ok, str(adaptor.GetType()))
        if not ok:
            continue
        bs = adaptor.BSpline()
        n = bs.NbPoles()
        poles = [(bs.Pole(i + 1).X(), bs.Pole(i + 1).Y(), bs.Pole(i + 1).Z()) for i in range(n)]
        weights = [bs.Weight(i + 1) for i in range(n)]
        knots = [bs.Knot(i + 1) for i in range(bs.NbKnots())]
        mults = [bs.Multiplicity(i + 1) for i in range(bs.NbKnots())]
        same = (
            bs.Degree() == w["degree"]
            and poles == [tuple(p) for p in w["poles"]]
            and weights == w["weights"]
            and knots == w["knots"]
            and mults == w["mults"]
        )
        diff = max((abs(a - b) for p, q in zip(poles, w["poles"]) for a, b in zip(p, q)), default=float("inf"))
        check(f"{name} curve {k}: degree, poles, weights, knots bit-exact", same,
              f"degree {bs.Degree()}, {n} poles, max |pole diff| {diff:.3g}")


def check_stl(path, want):
    from OCP.StlAPI import StlAPI_Reader
    from OCP.TopoDS import TopoDS_Shape

    name = os.path.basename(path)
    data = open(path, "rb").read()
    n = want["triangles"]
    if want["ascii"]:
        text = data.decode("ascii")
        check(f"{name}: {text.count('endfacet')} ASCII facets", text.count("endfacet") == n, f"expected {n}")
    else:
        count = struct.unpack("<I", data[80:84])[0]
        check(f"{name}: {len(data)} bytes = 84 + 50 * {count}", len(data) == 84 + 50 * n and count == n)
    shape = TopoDS_Shape()
    ok = StlAPI_Reader().Read(shape, path)
    faces = len(faces_of(shape)) if ok else 0
    check(f"{name}: StlAPI_Reader reads {faces} triangles", ok and faces == n)


def check_dxf(path, want):
    import ezdxf

    name = os.path.basename(path)
    doc = ezdxf.readfile(path)
    auditor = doc.audit()
    check(
        f"{name}: ezdxf audit ({doc.dxfversion})",
        not auditor.has_errors and doc.dxfversion == "AC1009",
        f"{len(auditor.errors)} error(s), {len(auditor.fixes)} fix(es)",
    )
    layers = sorted(l.dxf.name for l in doc.layers if l.dxf.name != "0")
    check(f"{name}: layers {layers}", all(l in layers for l in want["layers"]))
    msp = doc.modelspace()
    cut = [e for e in msp if e.dxf.layer == "CUT"]
    check(f"{name}: one CUT polyline", len(cut) == 1 and cut[0].dxftype() == "POLYLINE", str([e.dxftype() for e in cut]))
    if not cut or cut[0].dxftype() != "POLYLINE":
        return
    poly = cut[0]
    pts = [(v.dxf.location.x, v.dxf.location.y) for v in poly.vertices]
    check(f"{name}: CUT outline closed with {len(pts)} points", poly.is_closed and len(pts) == want["cut_points"])
    n = len(pts)
    area = abs(0.5 * sum(pts[k][0] * pts[(k + 1) % n][1] - pts[(k + 1) % n][0] * pts[k][1] for k in range(n)))
    perimeter = sum(math.dist(pts[k], pts[(k + 1) % n]) for k in range(n))
    rel_a = abs(area - want["cut_area"]) / want["cut_area"]
    rel_p = abs(perimeter - want["cut_perimeter"]) / want["cut_perimeter"]
    check(f"{name}: CUT area {area!r}", rel_a <= 1e-12, f"expected {want['cut_area']!r}, relative {rel_a:.2g}")
    check(f"{name}: CUT perimeter {perimeter!r}", rel_p <= 1e-12, f"expected {want['cut_perimeter']!r}, relative {rel_p:.2g}")
    others = [e for e in msp if e.dxf.layer != "CUT" and e.dxftype() in ("LINE", "POLYLINE")]
    texts = [e for e in msp if e.dxftype() == "TEXT"]
    check(
        f"{name}: {len(others) + 1} polylines/lines and {len(texts)} label(s)",
        len(others) + 1 == want["polylines"] and len(texts) == want["labels"],
    )


def check_unroll(folder, report_path):
    """The files of `examples/unroll.rs` against its JSON report: the STEP
    and IGES surface read as one valid B-spline face, the STL read, the DXF
    outline equal to the report's outline (shoelace area and perimeter) and
    within the chord tolerance of the exact flat area, the SVG well formed."""
    import ezdxf
    import xml.etree.ElementTree as ET

    report = json.load(open(report_path))
    for name, kind in (("surface.step", "step"), ("surface.igs", "iges")):
        path = os.path.join(folder, name)
        shape = read_cad(path, kind)
        if shape is None:
            continue
        from OCP.BRepCheck import BRepCheck_Analyzer

        faces = faces_of(shape)
        check(f"{name}: 1 face", len(faces) == 1, f"{len(faces)} face(s)")
        check(f"{name}: BRepCheck_Analyzer valid", BRepCheck_Analyzer(shape).IsValid())
        for face in faces[:1]:
            bs, kind_of = bspline_of(face)
            check(f"{name}: Geom_BSplineSurface", bs is not None, str(kind_of))
            if bs is not None:
                check(f"{name}: degree 1 along the rulings", bs.VDegree() == 1, f"({bs.UDegree()}, {bs.VDegree()})")
    from OCP.StlAPI import StlAPI_Reader
    from OCP.TopoDS import TopoDS_Shape

    path = os.path.join(folder, "surface.stl")
    data = open(path, "rb").read()
    count = struct.unpack("<I", data[80:84])[0]
    check(f"surface.stl: {len(data)} bytes = 84 + 50 * {count}", len(data) == 84 + 50 * count and count > 0)
    shape = TopoDS_Shape()
    ok = StlAPI_Reader().Read(shape, path)
    check(f"surface.stl: StlAPI_Reader reads {len(faces_of(shape)) if ok else 0} triangles", ok and len(faces_of(shape)) == count)

    outline = report["outline"]
    n = len(outline)
    want_area = 0.5 * sum(outline[k][0] * outline[(k + 1) % n][1] - outline[(k + 1) % n][0] * outline[k][1] for k in range(n))
    check("report: outline counter-clockwise", want_area > 0, f"signed area {want_area!r}")
    want_perimeter = sum(math.dist(outline[k], outline[(k + 1) % n]) for k in range(n))
    doc = ezdxf.readfile(os.path.join(folder, "flat.dxf"))
    auditor = doc.audit()
    check(f"flat.dxf: ezdxf audit ({doc.dxfversion})", not auditor.has_errors and doc.dxfversion == "AC1009",
          f"{len(auditor.errors)} error(s), {len(auditor.fixes)} fix(es)")
    msp = doc.modelspace()
    cut = [e for e in msp if e.dxf.layer == "CUT" and e.dxftype() == "POLYLINE"]
    check("flat.dxf: one closed CUT polyline", len(cut) == 1 and cut[0].is_closed)
    if cut:
        pts = [(v.dxf.location.x, v.dxf.location.y) for v in cut[0].vertices]
        m = len(pts)
        area = 0.5 * sum(pts[k][0] * pts[(k + 1) % m][1] - pts[(k + 1) % m][0] * pts[k][1] for k in range(m))
        perimeter = sum(math.dist(pts[k], pts[(k + 1) % m]) for k in range(m))
        check(f"flat.dxf: CUT area {area!r} = the report outline's", abs(area - want_area) <= 1e-12 * abs(want_area))
        check(f"flat.dxf: CUT perimeter {perimeter!r} = the report outline's", abs(perimeter - want_perimeter) <= 1e-12 * want_perimeter)
        rel = abs(abs(area) - report["area_flat"]) / report["area_flat"]
        check(f"flat.dxf: CUT area within the chord tolerance of area_flat {report['area_flat']!r}", rel <= 1e-5, f"relative {rel:.2g}")
        rel = abs(sum(report["boundary_lengths_flat"]) - perimeter) / perimeter
        check("flat.dxf: CUT perimeter = the flat boundary lengths", rel <= 1e-5, f"relative {rel:.2g}")
    layers = {e.dxf.layer for e in msp}
    check(f"flat.dxf: layers {sorted(layers)}", "CUT" in layers and ("RULING" in layers or "BEND" in layers))
    root = ET.parse(os.path.join(folder, "flat.svg")).getroot()
    check("flat.svg: well-formed SVG", root.tag.endswith("svg") and root.get("width", "").endswith("mm"), str(root.attrib.get("width")))


def main():
    if len(sys.argv) == 4 and sys.argv[1] == "--unroll":
        check_unroll(sys.argv[2], sys.argv[3])
        print(f"readback: {len(PASSED)} passed, {len(FAILED)} failed")
        return 1 if FAILED else 0
    if len(sys.argv) != 2:
        print(__doc__)
        return 2
    folder = sys.argv[1]
    expected = json.load(open(os.path.join(folder, "expected.json")))
    for kind in ("step", "iges"):
        for name, surfaces in expected[kind].items():
            check_cad(os.path.join(folder, name), kind, surfaces)
    for name, want in expected.get("iges_curves", {}).items():
        check_iges_curves(os.path.join(folder, name), want)
    for name, want in expected["stl"].items():
        check_stl(os.path.join(folder, name), want)
    for name, want in expected["dxf"].items():
        check_dxf(os.path.join(folder, name), want)
    print(f"readback: {len(PASSED)} passed, {len(FAILED)} failed")
    return 1 if FAILED else 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/python3
"""Why the staggered nonlocal beam loses its fibre-bridged tail (issue 5): profiles across the
cracks of the point's own softening strain k_s, the neighbours' share c, the self weight
alpha*_II, the regularized strain x (where the law is evaluated) and the damage, at the VTU frames
of one run (cell averages of the 2 x 2 Gauss points, material axis 1 = x, the bending direction).

    /usr/bin/python3 scripts/four_point_bending_nonlocal_profiles.py [--fracas build/fracas]
        [--mesh fine] [--frames 10] [--step-mm 0.0003125] [--out output/fpb_profiles]
        [--set "Material model/Orthotropic damage/Over-nonlocal factor=2"] [--reuse]
        [--csv results/four_point_bending_nonlocal_profiles.csv] [--png results/...png]
        [--rows bottom,quarter,mid]

Runs scripts/four_point_bending.py's case (hinged plates, staggered nonlocal) with
Output/VTU frames = --frames, reads the VTU files (deal.II's zlib-compressed binary) and writes
  --csv:   frame, disp_mm, row (bottom / quarter / mid), x_mm, k_s, share, self_weight, x_reg,
           rho (own radius), damage, sxx_MPa, for the cells of the three rows between the
           supports;
  summary: per frame, over the cells of the constant-moment zone and the plate zones (33-77 mm):
           cells on the tail (0.0109 <= x < 0.144: the fibre-bridged segment of the law,
           carrying stress), fully damaged (x >= 0.144), and of those the ones driven by the
           neighbours (share c > alpha k_s, i.e. more than half of ]k_s[ = alpha k_s + c comes
           from the other points) and the ones whose own strain rho is below the failure strain
           (a local law at their own strain would still carry stress); the fully damaged width of
           the bottom row around each crack.
"""
import argparse
import base64
import csv
import os
import re
import struct
import sys
import xml.etree.ElementTree as ET
import zlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
import four_point_bending as fpb  # noqa: E402

K1, KT = 0.144, 0.0109  # failure strain, start of the tail segment (Table 4.2)
X_LOAD = (38.333, 71.667)


def decode(text, compressed, dtype):
    text = "".join(text.split())
    if not compressed:
        raw = base64.b64decode(text)
        n = struct.unpack("<I", raw[:4])[0]
        return np.frombuffer(raw[4:4 + n], dtype=dtype)
    # header: nblocks, block size, last block size, compressed sizes (UInt32), base64 on its own
    h0 = base64.b64decode(text[:8])
    nblocks = struct.unpack("<I", h0[:4])[0]
    hlen = 4 * (3 + nblocks)
    hchars = 4 * ((hlen + 2) // 3)
    header = struct.unpack("<%dI" % (3 + nblocks), base64.b64decode(text[:hchars])[:hlen])
    data = base64.b64decode(text[hchars:])
    out, pos = [], 0
    for b in range(nblocks):
        size = header[3 + b]
        out.append(zlib.decompress(data[pos:pos + size]))
        pos += size
    return np.frombuffer(b"".join(out), dtype=dtype)


def read_vtu(path):
    root = ET.parse(path).getroot()
    compressed = root.get("compressor") is not None
    piece = root.find(".//Piece")
    types = {"Float32": np.float32, "Float64": np.float64, "Int32": np.int32, "UInt8": np.uint8, "Int64": np.int64}
    pts = piece.find("Points/DataArray")
    P = decode(pts.text, compressed, types[pts.get("type")]).reshape(-1, 3)
    cells = {a.get("Name"): decode(a.text, compressed, types[a.get("type")]) for a in piece.find("Cells")}
    data = {}
    for sec in ("PointData", "CellData"):
        s = piece.find(sec)
        if s is None:
            continue
        for a in s:
            v = decode(a.text, compressed, types[a.get("type")])
            data[(sec, a.get("Name"))] = v
    return P, cells, data


def cell_fields(path, names):
    """Per cell (deal.II patch): centroid and the named fields (cell data written as point data)."""
    P, cells, data = read_vtu(path)
    off = cells["offsets"].astype(int)
    conn = cells["connectivity"].astype(int)
    start = np.concatenate([[0], off[:-1]])
    first = conn[start]
    xc = np.array([P[conn[s:e]].mean(axis=0) for s, e in zip(start, off)])
    out = {"x": xc[:, 0], "y": xc[:, 1]}
    for n in names:
        if ("PointData", n) in data:
            v = data[("PointData", n)]
            out[n] = v[first] if len(v) == len(P) else v
        elif ("CellData", n) in data:
            out[n] = data[("CellData", n)]
        else:
            raise KeyError(n)
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--fracas", default=os.path.join(ROOT, "build", "fracas"))
    ap.add_argument("--mesh", default="fine")
    ap.add_argument("--frames", type=int, default=10)
    ap.add_argument("--step-mm", type=float, default=0.0003125)
    ap.add_argument("--end-displacement", type=float, default=5e-4)
    ap.add_argument("--out", default=os.path.join(ROOT, "output", "fpb_profiles"))
    ap.add_argument("--set", action="append", default=[])
    ap.add_argument("--reuse", action="store_true", help="read the VTU files already under --out")
    ap.add_argument("--csv", default=None)
    ap.add_argument("--png", default=None)
    ap.add_argument("--rows", default="bottom,quarter,mid", help="rows of cells written to --csv")
    a = ap.parse_args()
    if not a.reuse:
        rc, wall = fpb.run_case(a.fracas, a.mesh, "staggered_nonlocal", a.end_displacement, a.step_mm, a.out,
                                a.set + ["Output/VTU frames=%d" % a.frames], "hinged")
        print("run: rc %d, %.0f s" % (rc, wall), flush=True)
    pvd = ET.parse(os.path.join(a.out, "solution.pvd")).getroot()
    frames = []
    for ds in pvd.iter("DataSet"):
        t = float(ds.get("timestep"))
        f = os.path.join(a.out, ds.get("file"))
        vtu = re.sub(r"\.pvtu$", ".0.vtu", f)
        frames.append((t, vtu))
    h = fpb.read_history(a.out)
    d_hist = h["load_factor"] * a.end_displacement * 1e3
    P_hist = -h["reaction_load_y"] * fpb.B
    names = ["softening strain 1", "nonlocal neighbour share 1", "nonlocal self weight",
             "regularized effective strain 1", "damage surface radius 1", "damage I", "damage II", "stress_xx"]
    rows_out, summary, prof = [], [], {}
    for k, (t, vtu) in enumerate(frames):
        F = cell_fields(vtu, names)
        disp = t * a.end_displacement * 1e3
        load = float(np.interp(disp, d_hist, P_hist))
        x, y = F["x"] * 1e3, F["y"] * 1e3
        ks, c, al = F["softening strain 1"], F["nonlocal neighbour share 1"], F["nonlocal self weight"]
        xr, rho = F["regularized effective strain 1"], F["damage surface radius 1"]
        w = np.maximum(F["damage I"], F["damage II"])
        ys = np.unique(np.round(y, 6))
        dy = ys[1] - ys[0]
        row_of = {"bottom": ys[0], "quarter": ys[len(ys) // 4], "mid": ys[len(ys) // 2]}
        zone = (x > 33.) & (x < 77.)
        tail = zone & (xr >= KT) & (xr < K1)
        full = zone & (xr >= K1)
        by_nb = full & (c > al * ks)
        own_small = full & (rho < K1)
        soft = zone & (ks > 0.)
        bottom = np.isclose(y, ys[0])
        widths = []
        for lo, hi in ((33., 55.), (55., 77.)):
            sel = bottom & (x > lo) & (x < hi) & (xr >= K1)
            widths.append(float(np.ptp(x[sel]) + (x[1] - x[0] if False else 0.)) if sel.any() else 0.)
        # cell width from the bottom row's spacing
        xb = np.sort(x[bottom])
        hx = float(np.median(np.diff(xb)))
        widths = [wd + hx if wd > 0 else 0. for wd in widths]
        # the crack cell of each half: the largest own softening strain in the bottom row
        crack = []
        for lo, hi in ((33., 55.), (55., 77.)):
            sel = np.where(bottom & (x > lo) & (x < hi))[0]
            crack.append(sel[np.argmax(ks[sel])] if len(sel) else -1)
        summary.append(dict(frame=k, disp_mm=disp, load_N=load, softening_cells=int(soft.sum()),
                            tail_cells=int(tail.sum()), full_cells=int(full.sum()),
                            full_by_neighbours=int(by_nb.sum()), full_own_rho_below_k1=int(own_small.sum()),
                            bottom_full_width_mm=widths, h_mm=hx,
                            crack_ks=[float(ks[i]) for i in crack], crack_share=[float(c[i]) for i in crack],
                            crack_alpha=[float(al[i]) for i in crack], crack_x=[float(xr[i]) for i in crack]))
        for rname, yr in row_of.items():
            if rname not in a.rows.split(","):
                continue
            sel = np.where(np.isclose(y, yr) & (x > 5.) & (x < 105.))[0]
            sel = sel[np.argsort(x[sel])]
            for i in sel:
                rows_out.append((k, disp, rname, x[i], ks[i], c[i], al[i], xr[i], rho[i], w[i], F["stress_xx"][i] / 1e6))
            prof[(k, rname)] = (x[sel], ks[sel], c[sel], al[sel], xr[sel], w[sel], F["stress_xx"][sel] / 1e6)
    print("frame disp_mm load_N softening tail full full_by_neighbours full_own_rho<k1 bottom_full_width_mm "
          "| left crack cell: k_s share alpha x")
    for s in summary:
        print("%2d %.3f %6.1f %5d %4d %4d %4d %4d %s | %.4g %.4g %.4g %.4g" % (
            s["frame"], s["disp_mm"], s["load_N"], s["softening_cells"], s["tail_cells"], s["full_cells"],
            s["full_by_neighbours"], s["full_own_rho_below_k1"], "/".join("%.2f" % v for v in s["bottom_full_width_mm"]),
            s["crack_ks"][0], s["crack_share"][0], s["crack_alpha"][0], s["crack_x"][0]))
    if a.csv:
        with open(a.csv, "w") as f:
            f.write("frame,disp_mm,row,x_mm,softening_strain,neighbour_share,self_weight,regularized_strain,"
                    "own_radius,damage,sxx_MPa\n")
            for r in rows_out:
                f.write("%d,%.4f,%s,%.4f,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g\n" % r)
        with open(re.sub(r"\.csv$", "_summary.csv", a.csv), "w") as f:
            f.write("frame,disp_mm,load_N,softening_cells,tail_cells,full_cells,full_by_neighbours,"
                    "full_own_rho_below_k1,bottom_full_width_left_mm,bottom_full_width_right_mm,"
                    "left_crack_ks,left_crack_share,left_crack_self_weight,left_crack_x\n")
            for s in summary:
                f.write("%d,%.4f,%.2f,%d,%d,%d,%d,%d,%.3f,%.3f,%.6g,%.6g,%.6g,%.6g\n" % (
                    s["frame"], s["disp_mm"], s["load_N"], s["softening_cells"], s["tail_cells"], s["full_cells"],
                    s["full_by_neighbours"], s["full_own_rho_below_k1"], s["bottom_full_width_mm"][0],
                    s["bottom_full_width_mm"][1], s["crack_ks"][0], s["crack_share"][0], s["crack_alpha"][0],
                    s["crack_x"][0]))
    if a.png:
        ks_frames = [k for k in range(len(frames)) if 0.15 <= frames[k][0] * a.end_displacement * 1e3 <= 0.31]
        fig, axes = plt.subplots(3, 1, figsize=(8, 8), sharex=True)
        for k in ks_frames:
            xx, ks, c, al, xr, w, sx = prof[(k, "bottom")]
            lab = "%.2f mm" % (frames[k][0] * a.end_displacement * 1e3)
            l, = axes[0].semilogy(xx, np.maximum(ks, 1e-6), label=lab)
            axes[0].semilogy(xx, np.maximum(c, 1e-6), ls="--", color=l.get_color())
            axes[1].plot(xx, xr, color=l.get_color(), label=lab)
            axes[2].plot(xx, sx, color=l.get_color(), label=lab)
        axes[0].set_ylabel("own k_s (solid), share c (dashed)")
        axes[1].axhline(K1, color="k", ls=":", lw=0.8)
        axes[1].axhline(KT, color="grey", ls=":", lw=0.8)
        axes[1].set_ylabel("regularized x")
        axes[2].set_ylabel("sigma_xx (MPa)")
        axes[2].set_xlabel("x (mm), bottom row of cells")
        for ax in axes:
            for xl in X_LOAD:
                ax.axvline(xl, color="c", lw=0.6)
            ax.set_xlim(30, 80)
            ax.grid(alpha=0.3)
        axes[0].legend(fontsize=7, ncol=2)
        axes[0].set_title("staggered nonlocal, %s mesh, %s" % (a.mesh, " ".join(a.set) or "m = 1"), fontsize=8)
        fig.tight_layout()
        fig.savefig(a.png, dpi=110)


if __name__ == "__main__":
    main()

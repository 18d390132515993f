#!/usr/bin/python3
"""inclusion_nonperiodic.msh: inclusion_periodic.msh with the interior nodes of the edge x = 1 shifted
by 0.01 along y, so that opposite edges no longer carry the same face mesh (for the bad-input test)."""
lines = open("inclusion_periodic.msh").read().split("\n")
out, i = [], 0
while i < len(lines):
    out.append(lines[i])
    if lines[i] == "$Nodes":
        n = int(lines[i + 1]); out.append(lines[i + 1])
        for k in range(n):
            t = lines[i + 2 + k].split()
            x, y = float(t[1]), float(t[2])
            if abs(x - 1) < 1e-12 and 1e-12 < y < 1 - 1e-12:
                t[2] = repr(y + 0.01 * y * (1 - y) * 4)
            out.append(" ".join(t))
        i += 2 + n
        continue
    i += 1
open("inclusion_nonperiodic.msh", "w").write("\n".join(out))

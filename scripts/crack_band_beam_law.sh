#!/bin/bash
# The 1D crack-band bar (prm/crack_band.prm's scene) with the four-point beam's material: E = 8.5 GPa,
# the three-segment law of prm/four_point_bending.prm (7.647e-4 : 6.5 MPa, 0.0109 : 2.15 MPa,
# 0.144 : 0), h_ref = R = 2.6 mm, bar 50 mm, pulled at 0.1 m/s for 6 ms (end displacement 0.6 mm,
# past the separation of the crack at about 0.4 mm). Does the seed's nonlocal operator keep this
# law's fracture energy across meshes in 1D? (issue 5, session 11). About 2 min on one core.
#   bash scripts/crack_band_beam_law.sh [build/fracas]         (OUT=output/crack_band_beam_law)
# Writes results/crack_band_beam_law.csv: elements, h_mm, R_over_h, method, dissipated energy per
# crack section (J/m^2) and over G_f = h_ref times the area under the law.
set -e
cd "$(dirname "$0")/.."
FRACAS=${1:-build/fracas}
OUT=${OUT:-output/crack_band_beam_law}
M="Material model/Orthotropic damage/"
CSV=results/crack_band_beam_law.csv
mkdir -p $OUT
GF=$(/usr/bin/python3 -c "
import numpy as np
x = [0., 7.6470588235294e-4, 0.0109, 0.144]; s = [0., 6.5e6, 2.15e6, 0.]
print('%.6g' % (2.6e-3 * np.trapz(s, x)))")
echo "elements,h_mm,R_over_h,method,dissipated_per_area_J_m2,over_Gf" > $CSV
for n in 20 40 80 160; do
  for method in rescaling "staggered nonlocal"; do
    out=$OUT/${method// /_}-$n
    "$FRACAS" prm/crack_band.prm --output-dir $out \
      --set "Scene/Crack band bar/Length=0.05" --set "Scene/Crack band bar/Elements=$n" \
      --set "Scene/Crack band bar/Velocity=0.1" --set "Time integrator/Explicit central difference/End time=6e-3" \
      --set "${M}Young's moduli=8.5e9, 8.5e9, 8.5e9" --set "${M}Shear moduli=4.25e9, 4.25e9, 4.25e9" \
      --set "${M}Density=2000" \
      --set "${M}Onset effective strains=7.6470588235294e-4, 7.6470588235294e-4, 7.6470588235294e-4" \
      --set "${M}Failure effective strains=0.144, 0.144, 0.144" --set "${M}Damage law=piecewise linear" \
      --set "${M}Piecewise linear law=7.6470588235294e-4:6.5e6, 0.0109:2.15e6, 0.144:0" \
      --set "${M}Reference element size=2.6e-3" --set "${M}Nonlocal radius=2.6e-3" \
      --set "${M}Regularization=$method" > $out.log 2>&1 || { echo "run $out failed (see $out.log)"; exit 1; }
    /usr/bin/python3 -c "
import json
s = json.load(open('$out/summary.json'))
g = s['metrics']['dissipated_per_area']
h = 50. / $n
print('$n,%.4g,%.3g,$method,%.2f,%.4f' % (h, 2.6 / h, g, g / $GF))" >> $CSV
  done
done
echo "G_f = $GF J/m^2"; column -s, -t $CSV

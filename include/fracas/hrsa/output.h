#pragma once
// Outputs of a unit cell: inclusion list (CSV), voxel phase map (legacy VTK, binary uint8, for
// the homogenized-elastic RVE), surface (ASCII PLY, for ParaView), DEM starting packing (CSV).
#include <fracas/hrsa/packing.h>

#include <string>
#include <vector>

namespace fracas::hrsa
{
  /** id,shape,phase,x,y,z,a,b,c,r00,...,r22,volume (rotation row-major; columns = local axes). */
  void write_inclusions_csv(const UnitCell &cell, const std::string &path);

  /** DEM packing: a "# cell_size L periodic 0|1" line then x,y,z,radius (spheres only). */
  void write_dem_packing_csv(const UnitCell &cell, const std::string &path);

  /** Voxel phase map with n^3 voxels: phase at each voxel centre (0 matrix; otherwise the largest
   *  phase... fibre 1 wins over binder 2 where both; periodic images included). */
  std::vector<unsigned char> voxelize(const UnitCell &cell, int n);
  /** Fraction of voxels of the given phase. */
  double voxel_fraction(const std::vector<unsigned char> &voxels, int phase);
  void   write_voxels_vtk(const std::vector<unsigned char> &voxels, int n, double L, const std::string &path);

  /** Triangulated exact shapes (all images that touch the cell), phase as a face property. */
  void write_surface_ply(const UnitCell &cell, const std::string &path, int resolution = 12);

  /** Eq. (5.6) calibration: relative volume lost by voxelizing at n voxels per side, measured on
   *  the given cell: V_err = (phi_exact - phi_voxel) / phi_voxel... returned as
   *  phi_exact / phi_voxel - 1, so that phi_gen = phi_act (1 + V_err) gives phi_voxel ~ phi_act. */
  double voxel_volume_error(const UnitCell &cell, int n, int phase = 1);
} // namespace fracas::hrsa

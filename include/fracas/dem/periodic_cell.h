#pragma once
// Periodic deformable unit cell (seed §2.2.3, eq. 2.45 with periodic boundaries, §2.3.1).
//
// The cell is the parallelepiped spanned by the columns of H (metres). A grain at fractional
// coordinates s sits at x = H s; its periodic images sit at H (s + n), n integer. A prescribed
// velocity gradient L deforms the cell affinely, H <- (I + L dt) H, and carries every grain with
// it (x <- (I + L dt) x); grains move relative to that affine field with their fluctuating
// ("peculiar") velocity. Plain C++/Eigen: no finite elements here.
#include <Eigen/Dense>

#include <cmath>

namespace fracas::dem
{
  struct PeriodicCell
  {
    Eigen::Matrix3d H = Eigen::Matrix3d::Identity();

    double volume() const { return std::abs(H.determinant()); }

    /** Distance between opposite faces, for each pair of faces (face k is spanned by the two
     *  other columns of H). A cell-list bin must be at least the cut-off wide in each. */
    Eigen::Vector3d perpendicular_widths() const
    {
      const double    V = volume();
      Eigen::Vector3d w;
      for (int k = 0; k < 3; ++k)
        w[k] = V / H.col((k + 1) % 3).cross(H.col((k + 2) % 3)).norm();
      return w;
    }

    /** Affine increment with a deformation-gradient increment dF: H <- dF H. Grains stored in
     *  fractional coordinates follow automatically (the affine remap x <- dF x). */
    void deform(const Eigen::Matrix3d &dF) { H = dF * H; }
  };
} // namespace fracas::dem

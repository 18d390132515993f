#pragma once
// HDF5 state of a periodic DEM unit cell (issue #7, item 7), beside the binary UnitCell::save():
// everything a quadrature point needs to resume exactly, in a self-describing file.
//
// Layout (each dataset has a "units" and a "description" attribute):
//   /                       format = "fracas dem unit cell", format_version = 1, n_grains
//   /cell/H                 [3][3] m      cell matrix (columns span the cell)
//   /cell/velocity_gradient [3][3] 1/s
//   /cell/H_at_last_rebuild [3][3] m
//   /grains/fractional_position [N][3], position [N][3] m (= H s, for readers), radius [N] m,
//          mass [N] kg, inverse_mass, inverse_inertia, velocity [N][3] m/s, angular_velocity
//          [N][3] rad/s, force [N][3] N, torque [N][3] N m, rotation [N][3] rad (accumulated),
//          fractional_position_at_last_rebuild [N][3]
//   /contacts/start [N+1], i [M], j [M], image [M] (0..26), tangential_spring [M][3] N,
//          contact_force [M][3] N, in_contact [M]: the half Verlet list (i < j) with its history
//   /parameters/...  contact law (G, nu, mu, beta_n, beta_t), body damping, time step, time,
//          density, skin, step and rebuild counters, threads
//   /last_evaluation/... stress [3][3] Pa, sum of squared contact forces, contacts touching,
//          forces_valid, positions [N][3] m
// A restored cell continues bit-identically (tests/dem/hdf5_io.cc).
#include <fracas/dem/unit_cell.h>

#include <string>

namespace fracas::dem
{
  /** Write the full state of the cell. Throws std::runtime_error naming the file on failure. */
  void save_hdf5(const UnitCell &cell, const std::string &filename);

  /** Replace the cell's state by the one in the file. Throws std::runtime_error naming the file
   *  and the object when the file is not a fracas DEM state or a field is missing or inconsistent. */
  void load_hdf5(UnitCell &cell, const std::string &filename);
} // namespace fracas::dem

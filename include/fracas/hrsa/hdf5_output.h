#pragma once
// The inclusion list of a unit cell in HDF5 (issue #9, item 6), beside the CSV of output.h.
//
// Layout (one dataset per field, each with a "units" and a "description" attribute):
//   /                 attributes cell_size (double), periodic (int 0|1), length_unit (string),
//                     format ("fracas hrsa inclusions"), format_version (int)
//   /inclusions/shape      int    [N]       0 sphere, 1 ellipsoid, 2 cylinder, 3 spherocylinder
//   /inclusions/phase      int    [N]       1 inclusion/fibre, 2 binder
//   /inclusions/center     double [N][3]    length_unit
//   /inclusions/semi_axes  double [N][3]    length_unit (a, b, c; fibres: a = half length, b = c = radius)
//   /inclusions/rotation   double [N][3][3] 1 (row-major; columns are the local axes in the cell frame)
//   /inclusions/volume     double [N]       length_unit^3
// Written with the HDF5 C API; readable with h5py, h5dump or ParaView's HDF5 readers.
#include <fracas/hrsa/packing.h>

#include <string>

namespace fracas::hrsa
{
  /** Write the inclusion list. length_unit names the unit of the cell's lengths ("mm", "m", "1"). */
  void write_inclusions_hdf5(const UnitCell &cell, const std::string &path, const std::string &length_unit = "1");

  /** Read a file written by write_inclusions_hdf5 back into a unit cell (inclusions rebuilt with
   *  make_inclusion and the given envelope options). Throws std::runtime_error naming the file and
   *  the dataset on a missing or malformed field. */
  UnitCell read_inclusions_hdf5(const std::string &path, const EnvelopeOptions &envelope = {},
                                std::string *length_unit = nullptr);
} // namespace fracas::hrsa

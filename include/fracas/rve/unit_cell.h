#pragma once
// The description of a periodic unit cell Theta = ]0,l1[ x ]0,l2[ (x ]0,l3[) (seed eq. 4.1): its
// phases (isotropic or orthotropic elastic) and where they are. Sources: a homogeneous cell,
// parametric cells (laminate, centred circular/spherical inclusion, a list of inclusions, a
// fibre along an axis), a phase-per-cell voxel array, or a gmsh file with physical groups.
//
// Parameters (declared by UnitCellDescription::declare_parameters in the caller's subsection):
//   Cell type, Cell size, Elements per side, Global refinements, Polynomial degree,
//   Quadrature subdivisions, Phases, and the per-type entries below.
#include <deal.II/base/parameter_handler.h>

#include <fracas/rve/voigt.h>

#include <array>
#include <map>
#include <string>
#include <vector>

namespace fracas
{
  namespace rve
  {
    /** One elastic phase. C is the 3D stiffness in the cell frame (Voigt, engineering shear). */
    struct Phase
    {
      std::string name;
      Voigt6      C = Voigt6::Zero();
      double      density   = 0.;
      bool        isotropic = true;
      double      E = 0., nu = 0.; // isotropic phases only
    };

    /** Parse "name: isotropic E=.., nu=.. [rho=..]; name: orthotropic E1=.. E2=.. E3=.. nu12=..
        nu13=.. nu23=.. G12=.. G13=.. G23=.. [angle=.. (degrees, about axis 3)] [rho=..]".
        Throws InputError(parameter, ...). */
    std::vector<Phase> parse_phases(const std::string &text, const std::string &parameter);

    enum class CellType
    {
      homogeneous,
      laminate,
      inclusion,  // one centred circle (2D) / sphere (3D) at a given volume fraction
      inclusions, // a list of circles/spheres
      fibre,      // a cylinder along an axis (3D); in 2D only along axis 2 (its cross-section)
      fibres,     // 3D: a list of cylinders along coordinate axes (e.g. a wire mesh)
      voxels,
      gmsh
    };

    struct Inclusion
    {
      std::array<double, 3> centre{};
      double                radius = 0.;
      unsigned int          phase  = 1;
    };

    /** A straight fibre along a coordinate axis through (c[0], c[1]) in the other two axes (in
        increasing order), 3D only. */
    struct Fibre
    {
      unsigned int          axis = 0;
      std::array<double, 2> c{};
      double                radius = 0.;
      unsigned int          phase  = 1;
    };

    struct UnitCellDescription
    {
      unsigned int          dim  = 2;
      CellType              type = CellType::homogeneous;
      std::vector<Phase>    phases;
      std::array<double, 3> size{{1., 1., 1.}};
      unsigned int          elements_per_side       = 16;
      unsigned int          global_refinements      = 0;
      unsigned int          degree                  = 1;
      unsigned int          quadrature_subdivisions = 4;
      std::string           solver                  = "auto"; // auto|direct|cg
      // laminate
      unsigned int              normal_axis = 1;
      std::vector<double>       layer_fractions;
      std::vector<unsigned int> layer_phases;
      // inclusion / fibre
      double       volume_fraction = 0.1;
      unsigned int inclusion_phase = 1;
      unsigned int fibre_axis      = 0;
      // inclusions, fibres
      std::vector<Inclusion> inclusions;
      std::vector<Fibre>     fibres;
      // voxels (x fastest, then y, then z)
      std::array<unsigned int, 3> voxel_counts{{1, 1, 1}};
      std::vector<unsigned int>   voxels;
      // gmsh
      std::string                            mesh_file;
      std::map<unsigned int, unsigned int>   physical_to_phase;

      /** Where errors point: the subsection path of these parameters, e.g. "Scene/Homogenize". */
      std::string parameter_path;

      static void declare_parameters(dealii::ParameterHandler &prm);
      /** Reads and checks everything (overlaps, fractions, phase ids). Throws InputError. */
      void parse_parameters(dealii::ParameterHandler &prm, unsigned int dim,
                            const std::string &parameter_path);
      /** Checks independent of the parameter file (also for descriptions built in code). */
      void check() const;

      /** Whether the phase is a function of position (parametric cells) rather than of the mesh
          cell (homogeneous, voxels, gmsh). */
      bool phase_per_point() const;
      /** Phase at y (parametric cells only). */
      unsigned int phase_at(const std::array<double, 3> &y) const;
      /** The exact phase volume fractions of a parametric description (empty if not known). */
      std::vector<double> nominal_volume_fractions() const;
      /** Radius of the centred inclusion or fibre from volume_fraction. */
      double inclusion_radius() const;

      /** Canonical text of everything that determines the effective tensor (cache key). */
      std::string key() const;
      std::string parameter(const std::string &name) const { return parameter_path + "/" + name; }
    };

    std::string to_string(CellType t);
    /** Coordinate of a fibre's axis along direction d (d != f.axis). */
    double fibre_coordinate(const Fibre &f, unsigned int d);
  } // namespace rve
} // namespace fracas

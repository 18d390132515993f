// Issue 8 item 4 (seed §4.2): the orthotropic damage material takes its undamaged elastic
// constants from periodic homogenization of a unit cell ("Elastic constants = unit cell").
#define BOOST_TEST_MODULE damage_from_unit_cell
#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <boost/test/unit_test.hpp>

#include <fracas/core/input_error.h>
#include <fracas/material/orthotropic_damage.h>

namespace
{
  struct Mpi
  {
    Mpi()
    {
      static int    argc = 1;
      static char   name[] = "test";
      static char  *args[] = {name, nullptr};
      static char **argv   = args;
      static dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
    }
  };
  BOOST_GLOBAL_FIXTURE(Mpi);

  template <int dim>
  fracas::OrthotropicDamage<dim> make(const std::string &cell)
  {
    dealii::ParameterHandler prm;
    prm.enter_subsection("Material model");
    prm.enter_subsection("Orthotropic damage");
    fracas::OrthotropicDamage<dim>::declare_parameters(prm);
    prm.leave_subsection();
    prm.leave_subsection();
    prm.parse_input_from_string("subsection Material model\nsubsection Orthotropic damage\n"
                                "set Elastic constants = unit cell\nsubsection Unit cell\n" +
                                cell + "end\nend\nend\n");
    fracas::OrthotropicDamage<dim> m;
    prm.enter_subsection("Material model");
    prm.enter_subsection("Orthotropic damage");
    m.parse_parameters(prm);
    prm.leave_subsection();
    prm.leave_subsection();
    fracas::MaterialContext context;
    context.dim   = dim;
    context.plane = dim == 2 ? fracas::PlaneCondition::plane_stress : fracas::PlaneCondition::three_d;
    m.initialize(context);
    return m;
  }
} // namespace

BOOST_AUTO_TEST_CASE(homogeneous_cell_gives_its_phase)
{
  const auto m = make<3>("set Cell type = homogeneous\nset Cell size = 1, 1, 1\n"
                         "set Elements per side = 2\n"
                         "set Phases = a: isotropic E=10e9, nu=0.25\n");
  const auto &p = m.get_parameters();
  for (unsigned int i = 0; i < 3; ++i)
    {
      BOOST_TEST(p.young[i] == 10e9, boost::test_tools::tolerance(1e-9));
      BOOST_TEST(p.poisson[i] == 0.25, boost::test_tools::tolerance(1e-9));
      BOOST_TEST(p.shear[i] == 4e9, boost::test_tools::tolerance(1e-9));
    }
  BOOST_TEST(m.elastic_constants_source().find("unit cell") == 0u);
}

BOOST_AUTO_TEST_CASE(laminate_in_plane_modulus_is_the_voigt_average)
{
  // Layers normal to x3 with equal Poisson's ratios: along the layers the strains are uniform and
  // the lateral stresses vanish, so E1 = E2 = f_a E_a + f_b E_b exactly; across them E3 < E1.
  const auto m = make<3>("set Cell type = laminate\nset Cell size = 1, 1, 1\n"
                         "set Elements per side = 4\nset Layer normal = 2\n"
                         "set Layer fractions = 0.5, 0.5\nset Layer phases = 0, 1\n"
                         "set Phases = a: isotropic E=10e9, nu=0.2; b: isotropic E=40e9, nu=0.2\n");
  const auto &p = m.get_parameters();
  BOOST_TEST(p.young[0] == 25e9, boost::test_tools::tolerance(1e-6));
  BOOST_TEST(p.young[1] == 25e9, boost::test_tools::tolerance(1e-6));
  BOOST_TEST(p.young[2] < 0.8 * p.young[0]);
  // The damage model's engine was built on these constants: its L_11 is theirs.
  const auto L = m.elastic_stiffness();
  BOOST_TEST(L[0][0][0][0] > L[2][2][2][2]);
}

BOOST_AUTO_TEST_CASE(non_orthotropic_cell_is_refused_with_the_parameter)
{
  bool thrown = false;
  try
    {
      make<3>("set Cell type = homogeneous\nset Cell size = 1, 1, 1\nset Elements per side = 2\n"
              "set Phases = a: orthotropic E1=40e9 E2=10e9 E3=10e9 nu12=0.2 nu13=0.2 nu23=0.2 "
              "G12=5e9 G13=5e9 G23=4e9 angle=30\n");
    }
  catch (const fracas::InputError &e)
    {
      thrown = true;
      BOOST_TEST(std::string(e.what()).find("Material model/Orthotropic damage/Unit cell/Cell type") !=
                 std::string::npos);
    }
  BOOST_TEST(thrown);
}

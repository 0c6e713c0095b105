// The material-file parser (doc/Howto_mca.rst): values, derived moduli, and every error.
#include "mca_test.h"

#include "mca_material.h"

using namespace mca_test;
using LAMMPS_NS::MCA_NS::MaterialFile;

namespace {

const std::string D16T = "material D16T\n E 72.0e9\n nu 0.33\n density 2780\n yield 3.3e8\n"
                         " hardening 8.7e8\n sigma_t 4.6e8\n sigma_c 9.2e8\n eps_max 0.15\nend\n";

std::string parse_error(const std::string &text)
{
  Sim sim(MPI_COMM_SELF);
  MaterialFile file(sim.lmp, "pair mca");
  try {
    file.parse(text, "test.mca");
  } catch (LAMMPS_NS::LAMMPSException &e) {
    return e.what();
  }
  return "";
}

}    // namespace

TEST(MaterialFile, shipped_duralumin_file)
{
  Sim sim(MPI_COMM_SELF);
  sim.cmd("units si");
  MaterialFile file(sim.lmp, "pair mca");
  file.read(potential("duralumin.mca"));
  const int m = file.find_material("D16T");
  ASSERT_GE(m, 0);
  const auto &d = file.materials[m];
  EXPECT_DOUBLE_EQ(d.G, 72.0e9 / (2 * 1.33));
  EXPECT_DOUBLE_EQ(d.K, 72.0e9 / (3 * (1 - 0.66)));
  EXPECT_TRUE(file.materials[file.find_material("Tool")].rigid);
  ASSERT_NE(file.find_interface("Tool", "D16T"), nullptr);
  EXPECT_GT(file.find_interface("D16T", "Tool")->mu, 0.0);
}

TEST(MaterialFile, K_and_G_give_E_and_nu)
{
  Sim sim(MPI_COMM_SELF);
  MaterialFile file(sim.lmp, "pair mca");
  file.parse("material S\n K 175e9\n G 81e9\n density 7800\nend\n", "t");
  const auto &s = file.materials[0];
  EXPECT_NEAR(s.E, 9 * 175e9 * 81e9 / (3 * 175e9 + 81e9), 1.0);
  EXPECT_NEAR(s.nu, (3 * 175e9 - 2 * 81e9) / (2 * (3 * 175e9 + 81e9)), 1e-15);
}

TEST(MaterialFile, errors_name_block_key_and_range)
{
  struct Case {
    std::string text, want;
  };
  const Case cases[] = {
      {"material A\n E -1\n nu 0.3\n density 1\nend\n", "E = -1 out of range"},
      {"material A\n E 1e9\n nu 0.5\n density 1\nend\n", "0 < nu < 0.5"},
      {"material A\n E 1e9\n nu 0.3\nend\n", "density = 0 missing or out of range"},
      {"material A\n E 1e9\n density 1\nend\n", "'E' and 'nu' or as 'K' and 'G'"},
      {"material A\n E 1e9\n nu 0.3\n K 1e9\n G 1e9\n density 1\nend\n", "'E' and 'nu' or"},
      {"material A\n E 1e9\n nu 0.3\n density 1\n colour red\nend\n", "unknown key 'colour'"},
      {"material A\n E 1e9\n nu\n density 1\nend\n", "key 'nu' expects one value, got none"},
      {"material A\n E 1e9\n nu abc\n density 1\nend\n", "expects a number, got 'abc'"},
      {"material A\n E 1e9\n nu 0.3\n density 1\n", "not closed with 'end'"},
      {"material A\n E 1e9\n nu 0.3\n density 1\nend\nmaterial A\n E 1e9\n nu 0.3\n density "
       "1\nend\n",
       "duplicate material 'A'"},
      {"material A\n E 1e9\n nu 0.3\n density 1\n hardening -1\nend\n", "hardening = -1"},
      {"material A\n E 1e9\n nu 0.3\n density 1\n curve 0 1e8 0.1 0.9e8\nend\n",
       "curve stress must not decrease"},
      {"material A\n E 1e9\n nu 0.3\n density 1\n curve 0 1e8 0 2e8\nend\n",
       "curve eps_pl must increase"},
      {"material A\n E 1e9\n nu 0.3\n density 1\n curve 0 -1e8 0.1 2e8\nend\n", "valid: sigma > 0"},
      {"material A\n E 1e9\n nu 0.3\n density 1\n sigma_t 1e8\nend\n", "sigma_t, sigma_c, eps_max"},
      {"material A\n E 1e9\n nu 0.3\n density 1\n rigid maybe\nend\n", "expects yes or no"},
      {"", "no material block"},
      {"interface A B\n mu 0.3\nend\n", "unknown material 'A'"},
      {D16T + "interface D16T D16T\n mu -0.1\nend\n", "mu = -0.1 out of range"},
      {D16T +
           "interface D16T D16T\n sigma_link_min 2e8\n sigma_link_max 1e8\n W_min 1\n W_max "
           "1\nend\n",
       "sigma_link_max = 100000000 must be >= sigma_link_min"},
      {D16T +
           "interface D16T D16T\n sigma_link_min 1e8\n sigma_link_max 2e8\n W_min 1\n W_max "
           "2\nend\n",
       "W_max = 2 must be <= W_min = 1"},
      {D16T + "interface D16T D16T\n friction 0.3\nend\n", "unknown key 'friction'"},
      {D16T + "banana\n", "unknown keyword 'banana' outside a block"},
      // every key out of range, or without its value (doc/bad_input.rst)
      {"material A\n E 0\n nu 0.3\n density 1\nend\n", "E = 0 out of range (valid: E > 0 Pa)"},
      {"material A\n E 1e9\n nu 0\n density 1\nend\n", "nu = 0 out of range (valid: 0 < nu < 0.5)"},
      {"material A\n K 0\n G 1e9\n density 1\nend\n", "out of range (valid: K > 0, G > 0 Pa"},
      {"material A\n K 1e9\n G -1e9\n density 1\nend\n", "out of range (valid: K > 0, G > 0 Pa"},
      {"material A\n K 1e9\n G 1e9\nend\n", "density = 0 missing or out of range"},
      {"material A\n E 1e9\n nu 0.3\n density -5\nend\n", "density = -5 missing or out of range"},
      {"material A\n E 1e9\n nu 0.3\n density 1\n yield -1\nend\n",
       "yield = -1 out of range (valid: yield > 0 Pa, or omit for elastic)"},
      {"material A\n E 1e9\n nu 0.3\n density 1\n yield 1e8\n curve 0 1e8 0.1 2e8\nend\n",
       "give either 'yield'/'hardening' or 'curve'"},
      {"material A\n E 1e9\n nu 0.3\n density 1\n curve 0.1 1e8 0.2 2e8\nend\n",
       "curve must start at eps_pl = 0"},
      {"material A\n E 1e9\n nu 0.3\n density 1\n curve 0 1e8 0.1\nend\n",
       "key 'curve' expects pairs 'eps_pl sigma', at least two"},
      {"material A\n E 1e9\n nu 0.3\n density 1\n sigma_t 1e8\n sigma_c 0\n eps_max 0.1\nend\n",
       "sigma_c = 0 out of range (valid: sigma_c > 0 Pa)"},
      {"material A\n E 1e9\n nu 0.3\n density 1\n eps_max -0.1\nend\n",
       "eps_max = -0.1 out of range (valid: eps_max > 0)"},
      {"material A\n E 1e999\n nu 0.3\n density 1\nend\n",
       "key 'E' value 1e999 is beyond the range"},
      {"material A\n E 1e9\n nu 0.3\n density 1\n E\nend\n", "key 'E' expects one value, got none"},
      {"material A\n E 1e9 2e9\n nu 0.3\n density 1\nend\n", "key 'E' expects one value, got 2"},
      {"material A\n E 1e9\n nu 0.3\n density\nend\n", "key 'density' expects one value, got none"},
      {"material\n", "'material' expects one name"},
      {"material A\n E 1e9\n nu 0.3\n density 1\nend 1\n", "'end' takes no value"},
      {"material A\n E 1e9\n nu 0.3\n density 1\nmaterial B\n",
       "block not closed with 'end' before 'material'"},
      {D16T + "interface D16T\n mu 0.3\nend\n", "'interface' expects two material names"},
      {D16T + "interface D16T D16T\n mu 0.3\nend\ninterface D16T D16T\n mu 0.2\nend\n",
       "duplicate interface 'D16T D16T'"},
      {D16T + "interface D16T D16T\n eta -1\nend\n",
       "eta = -1 out of range (valid: eta >= 0 Pa s/m)"},
      {D16T + "interface D16T D16T\n mu\nend\n", "key 'mu' expects one value, got none"},
      {D16T +
           "interface D16T D16T\n sigma_link_min 0\n sigma_link_max 1e8\n W_min 2\n W_max 1\nend\n",
       "sigma_link_min = 0 out of range (valid: > 0 Pa)"},
      {D16T +
           "interface D16T D16T\n sigma_link_min 1e8\n sigma_link_max 2e8\n W_min 0\n W_max "
           "0\nend\n",
       "W_min = 0, W_max = 0 out of range (valid: > 0 J/m^3)"},
      {D16T + "interface D16T D16T\n sigma_link_min 1e8\nend\n",
       "sigma_link_max = 0 must be >= sigma_link_min = 100000000"},
      {D16T + "interface D16T D16T\n link_initial sometimes\nend\n",
       "key 'link_initial' expects yes or no, got 'sometimes'"},
      {D16T + "interface D16T D16T\n curve 0 1 1 2\nend\n", "unknown key 'curve'"},
      // heat (fix mca/thermal)
      {"material A\n E 1e9\n nu 0.3\n density 1\n conductivity -1\n heat_capacity 900\nend\n",
       "conductivity = -1 out of range (valid: conductivity > 0 W/m/K)"},
      {"material A\n E 1e9\n nu 0.3\n density 1\n conductivity 100\n heat_capacity 0\nend\n",
       "heat_capacity = 0 out of range (valid: heat_capacity > 0 J/kg/K)"},
      {"material A\n E 1e9\n nu 0.3\n density 1\n conductivity 100\nend\n",
       "material A: give both conductivity and heat_capacity"},
      {"material A\n E 1e9\n nu 0.3\n density 1\n taylor_quinney 1.2\nend\n",
       "taylor_quinney = 1.2 out of range (valid: 0 <= taylor_quinney <= 1)"},
      {"material A\n E 1e9\n nu 0.3\n density 1\n T_ref -3\nend\n",
       "T_ref = -3 out of range (valid: T_ref >= 0 K)"},
      {"material A\n E 1e9\n nu 0.3\n density 1\n jc_m 0\nend\n",
       "jc_m = 0 out of range (valid: jc_m > 0)"},
      {"material A\n E 1e9\n nu 0.3\n density 1\n conductivity 1\n heat_capacity 1\n jc_m "
       "1\nend\n",
       "material A: thermal softening needs both T_melt and jc_m"},
      {"material A\n E 1e9\n nu 0.3\n density 1\n conductivity 1\n heat_capacity 1\n T_melt "
       "250\n jc_m 1\nend\n",
       "material A: T_melt = 250 K must be > T_ref = 293.15 K"},
      {"material A\n E 1e9\n nu 0.3\n density 1\n T_melt 900\n jc_m 1\nend\n",
       "thermal softening (T_melt, jc_m) needs conductivity and heat_capacity"},
      {D16T + "interface D16T D16T\n contact_conductance -5\nend\n",
       "contact_conductance = -5 out of range (valid: contact_conductance >= 0 W/m^2/K)"},
  };
  for (const auto &c : cases) {
    const std::string msg = parse_error(c.text);
    print_error(msg);
    EXPECT_NE(msg.find(c.want), std::string::npos) << "input:\n" << c.text << "message: " << msg;
  }
}

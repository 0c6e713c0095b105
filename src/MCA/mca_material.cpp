/* ----------------------------------------------------------------------
   MCA package for LAMMPS: material and interface parameters: the material-file
   parser and writer (doc/pair_mca.rst, "Material file").
------------------------------------------------------------------------- */

#include "mca_material.h"

#include "comm.h"
#include "error.h"
#include "potential_file_reader.h"
#include "tokenizer.h"
#include "utils.h"

#include <cmath>
#include <cstdlib>
#include <mpi.h>

using namespace LAMMPS_NS;
using namespace MCA_NS;

/* ---------------------------------------------------------------------- */

void MaterialFile::read(const std::string &filename)
{
  std::string text;
  if (comm->me == 0) {
    // checks the "UNITS:" tag of the first line against the current unit style
    PotentialFileReader reader(lmp, filename, style + " material");
    char *line;
    while ((line = reader.next_line())) {
      text += line;
      if (text.empty() || text.back() != '\n') text += '\n';
    }
  }
  int n = static_cast<int>(text.size());
  MPI_Bcast(&n, 1, MPI_INT, 0, world);
  text.resize(n);
  MPI_Bcast(text.data(), n, MPI_CHAR, 0, world);
  parse(text, filename);
}

/* ---------------------------------------------------------------------- */

namespace {
double number(const std::string &word, const std::string &where, const std::string &key,
              Error *error)
{
  if (!utils::is_double(word))
    error->all(FLERR, "{}: key '{}' expects a number, got '{}'", where, key, word);
  // strtod, not std::stod: a value beyond the double range (1e999, 1e-999) must give this
  // error, not an uncaught std::out_of_range (the fuzz harness, tests/fuzz, checks it)
  // (an underflow gives 0 or a denormal, which the range checks then judge)
  const double v = std::strtod(word.c_str(), nullptr);
  if (!std::isfinite(v))
    error->all(FLERR, "{}: key '{}' value {} is beyond the range of a double", where, key, word);
  return v;
}

bool yesno(const std::string &word, const std::string &where, const std::string &key, Error *error)
{
  if (word == "yes") return true;
  if (word == "no") return false;
  error->all(FLERR, "{}: key '{}' expects yes or no, got '{}'", where, key, word);
  return false;
}
}    // namespace

void MaterialFile::parse(const std::string &text, const std::string &filename)
{
  materials.clear();
  interfaces.clear();
  const std::string head = style + " file " + filename;

  enum { NONE, MATERIAL, INTERFACE } block = NONE;
  Material mat;
  Interface ifc;
  bool has_E = false, has_nu = false, has_K = false, has_G = false;
  std::string where;

  for (const auto &line : Tokenizer(text, "\n").as_vector()) {
    auto words = Tokenizer(line).as_vector();
    if (words.empty()) continue;
    const std::string &key = words[0];
    const size_t nv = words.size() - 1;

    if (block == NONE) {
      if (key == "material") {
        if (nv != 1) error->all(FLERR, "{}: 'material' expects one name, got '{}'", head, line);
        if (find_material(words[1]) >= 0)
          error->all(FLERR, "{}: duplicate material '{}'", head, words[1]);
        mat = Material();
        mat.name = words[1];
        has_E = has_nu = has_K = has_G = false;
        where = head + ": material " + mat.name;
        block = MATERIAL;
      } else if (key == "interface") {
        if (nv != 2)
          error->all(FLERR, "{}: 'interface' expects two material names, got '{}'", head, line);
        if (find_interface(words[1], words[2]))
          error->all(FLERR, "{}: duplicate interface '{} {}'", head, words[1], words[2]);
        ifc = Interface();
        ifc.name1 = words[1];
        ifc.name2 = words[2];
        where = head + ": interface " + ifc.name1 + " " + ifc.name2;
        block = INTERFACE;
      } else {
        error->all(FLERR, "{}: unknown keyword '{}' outside a block (valid: material, interface)",
                   head, key);
      }
      continue;
    }

    if (key == "end") {
      if (nv != 0) error->all(FLERR, "{}: 'end' takes no value", where);
      if (block == MATERIAL) {
        if (has_E != has_nu || has_K != has_G || (has_E && has_K) || (!has_E && !has_K))
          error->all(FLERR, "{}: give the elastic constants as 'E' and 'nu' or as 'K' and 'G'",
                     where);
        if (has_E) {
          mat.G = mat.E / (2.0 * (1.0 + mat.nu));
          mat.K = mat.E / (3.0 * (1.0 - 2.0 * mat.nu));
        } else {
          if (!(mat.K > 0.0 && mat.G > 0.0))
            error->all(FLERR, "{}: K = {}, G = {} out of range (valid: K > 0, G > 0 Pa)", where,
                       mat.K, mat.G);
          mat.E = 9.0 * mat.K * mat.G / (3.0 * mat.K + mat.G);
          mat.nu = (3.0 * mat.K - 2.0 * mat.G) / (2.0 * (3.0 * mat.K + mat.G));
        }
        check_material(mat, where);
        materials.push_back(mat);
      } else {
        check_interface(ifc, where);
        interfaces.push_back(ifc);
      }
      block = NONE;
      continue;
    }
    if (key == "material" || key == "interface")
      error->all(FLERR, "{}: block not closed with 'end' before '{}'", where, key);

    if (key == "curve") {
      if (block != MATERIAL) error->all(FLERR, "{}: unknown key 'curve'", where);
      if (nv < 4 || nv % 2)
        error->all(FLERR, "{}: key 'curve' expects pairs 'eps_pl sigma', at least two", where);
      mat.curve.clear();
      for (size_t k = 1; k <= nv; ++k) mat.curve.push_back(number(words[k], where, key, error));
      continue;
    }
    if (nv != 1)
      error->all(FLERR, "{}: key '{}' expects one value, got {}", where, key,
                 nv == 0 ? std::string("none") : std::to_string(nv));
    const std::string &val = words[1];

    if (block == MATERIAL) {
      if (key == "E") {
        mat.E = number(val, where, key, error);
        has_E = true;
      } else if (key == "nu") {
        mat.nu = number(val, where, key, error);
        has_nu = true;
      } else if (key == "K") {
        mat.K = number(val, where, key, error);
        has_K = true;
      } else if (key == "G") {
        mat.G = number(val, where, key, error);
        has_G = true;
      } else if (key == "density") {
        mat.density = number(val, where, key, error);
      } else if (key == "yield") {
        mat.yield = number(val, where, key, error);
      } else if (key == "hardening") {
        mat.hardening = number(val, where, key, error);
      } else if (key == "sigma_t") {
        mat.sigma_t = number(val, where, key, error);
        if (!(mat.sigma_t > 0.0))
          error->all(FLERR, "{}: sigma_t = {} out of range (valid: sigma_t > 0 Pa)", where,
                     mat.sigma_t);
      } else if (key == "sigma_c") {
        mat.sigma_c = number(val, where, key, error);
        if (!(mat.sigma_c > 0.0))
          error->all(FLERR, "{}: sigma_c = {} out of range (valid: sigma_c > 0 Pa)", where,
                     mat.sigma_c);
      } else if (key == "eps_max") {
        mat.eps_max = number(val, where, key, error);
        if (!(mat.eps_max > 0.0))
          error->all(FLERR, "{}: eps_max = {} out of range (valid: eps_max > 0)", where,
                     mat.eps_max);
      } else if (key == "rigid") {
        mat.rigid = yesno(val, where, key, error);
      } else if (key == "conductivity") {
        mat.conductivity = number(val, where, key, error);
        if (!(mat.conductivity > 0.0))
          error->all(FLERR, "{}: conductivity = {} out of range (valid: conductivity > 0 W/m/K)",
                     where, mat.conductivity);
      } else if (key == "heat_capacity") {
        mat.heat_capacity = number(val, where, key, error);
        if (!(mat.heat_capacity > 0.0))
          error->all(FLERR, "{}: heat_capacity = {} out of range (valid: heat_capacity > 0 J/kg/K)",
                     where, mat.heat_capacity);
      } else if (key == "taylor_quinney") {
        mat.taylor_quinney = number(val, where, key, error);
        if (!(mat.taylor_quinney >= 0.0 && mat.taylor_quinney <= 1.0))
          error->all(FLERR,
                     "{}: taylor_quinney = {} out of range (valid: 0 <= taylor_quinney <= 1)",
                     where, mat.taylor_quinney);
      } else if (key == "T_ref") {
        mat.T_ref = number(val, where, key, error);
        if (!(mat.T_ref >= 0.0))
          error->all(FLERR, "{}: T_ref = {} out of range (valid: T_ref >= 0 K)", where, mat.T_ref);
      } else if (key == "T_melt") {
        mat.T_melt = number(val, where, key, error);
      } else if (key == "jc_m") {
        mat.jc_m = number(val, where, key, error);
        if (!(mat.jc_m > 0.0))
          error->all(FLERR, "{}: jc_m = {} out of range (valid: jc_m > 0)", where, mat.jc_m);
      } else {
        error->all(FLERR,
                   "{}: unknown key '{}' (valid: E nu K G density yield hardening curve "
                   "sigma_t sigma_c eps_max rigid conductivity heat_capacity taylor_quinney T_ref "
                   "T_melt jc_m end)",
                   where, key);
      }
    } else {
      if (key == "mu") {
        ifc.mu = number(val, where, key, error);
      } else if (key == "eta") {
        ifc.eta = number(val, where, key, error);
      } else if (key == "sigma_link_min") {
        ifc.sigma_link_min = number(val, where, key, error);
        ifc.bonding = true;
      } else if (key == "sigma_link_max") {
        ifc.sigma_link_max = number(val, where, key, error);
        ifc.bonding = true;
      } else if (key == "W_min") {
        ifc.W_min = number(val, where, key, error);
        ifc.bonding = true;
      } else if (key == "W_max") {
        ifc.W_max = number(val, where, key, error);
        ifc.bonding = true;
      } else if (key == "link_initial") {
        ifc.link_initial = yesno(val, where, key, error);
      } else if (key == "contact_conductance") {
        ifc.contact_conductance = number(val, where, key, error);
        if (!(ifc.contact_conductance >= 0.0))
          error->all(FLERR,
                     "{}: contact_conductance = {} out of range (valid: contact_conductance >= 0 "
                     "W/m^2/K)",
                     where, ifc.contact_conductance);
      } else {
        error->all(FLERR,
                   "{}: unknown key '{}' (valid: mu eta sigma_link_min sigma_link_max W_min "
                   "W_max link_initial contact_conductance end)",
                   where, key);
      }
    }
  }
  if (block != NONE) error->all(FLERR, "{}: block not closed with 'end' at end of file", where);
  for (const auto &f : interfaces)
    for (const auto &name : {f.name1, f.name2})
      if (find_material(name) < 0)
        error->all(FLERR, "{}: interface {} {} names unknown material '{}'", head, f.name1, f.name2,
                   name);
  if (materials.empty()) error->all(FLERR, "{}: no material block", head);
}

/* ---------------------------------------------------------------------- */

void MaterialFile::check_material(Material &m, const std::string &where)
{
  if (!(m.E > 0.0)) error->all(FLERR, "{}: E = {} out of range (valid: E > 0 Pa)", where, m.E);
  if (!(m.nu > 0.0 && m.nu < 0.5))
    error->all(FLERR, "{}: nu = {} out of range (valid: 0 < nu < 0.5)", where, m.nu);
  if (!(m.K > 0.0 && m.G > 0.0))
    error->all(FLERR, "{}: K = {}, G = {} out of range (valid: K > 0, G > 0 Pa, 0 < nu < 0.5)",
               where, m.K, m.G);
  if (!(m.density > 0.0))
    error->all(FLERR, "{}: density = {} missing or out of range (valid: density > 0 kg/m^3)", where,
               m.density);
  if (m.yield < 0.0)
    error->all(FLERR, "{}: yield = {} out of range (valid: yield > 0 Pa, or omit for elastic)",
               where, m.yield);
  if (m.hardening < 0.0)
    error->all(FLERR, "{}: hardening = {} out of range (valid: hardening >= 0 Pa)", where,
               m.hardening);
  if (!m.curve.empty()) {
    if (m.yield > 0.0) error->all(FLERR, "{}: give either 'yield'/'hardening' or 'curve'", where);
    if (m.curve[0] != 0.0)
      error->all(FLERR, "{}: curve must start at eps_pl = 0, got {}", where, m.curve[0]);
    for (size_t k = 0; k < m.curve.size(); k += 2) {
      if (!(m.curve[k + 1] > 0.0))
        error->all(FLERR, "{}: curve stress {} at eps_pl = {} out of range (valid: sigma > 0 Pa)",
                   where, m.curve[k + 1], m.curve[k]);
      if (k > 0 && !(m.curve[k] > m.curve[k - 2]))
        error->all(FLERR, "{}: curve eps_pl must increase, got {} after {}", where, m.curve[k],
                   m.curve[k - 2]);
      if (k > 0 && m.curve[k + 1] < m.curve[k - 1])
        error->all(FLERR, "{}: curve stress must not decrease, got {} after {}", where,
                   m.curve[k + 1], m.curve[k - 1]);
    }
  }
  if (m.sigma_t < 0.0 || m.sigma_c < 0.0 || m.eps_max < 0.0)
    error->all(FLERR, "{}: sigma_t, sigma_c, eps_max must be > 0 (got {}, {}, {})", where,
               m.sigma_t, m.sigma_c, m.eps_max);
  const int nfrac = (m.sigma_t > 0.0) + (m.sigma_c > 0.0) + (m.eps_max > 0.0);
  if (nfrac != 0 && nfrac != 3)
    error->all(FLERR, "{}: give all of sigma_t, sigma_c, eps_max (each > 0) or none", where);
  if ((m.conductivity > 0.0) != (m.heat_capacity > 0.0))
    error->all(FLERR, "{}: give both conductivity and heat_capacity (each > 0) or neither", where);
  if ((m.jc_m > 0.0) != (m.T_melt != 0.0))
    error->all(FLERR, "{}: thermal softening needs both T_melt and jc_m (or neither)", where);
  if (m.jc_m > 0.0 && !(m.T_melt > m.T_ref))
    error->all(FLERR, "{}: T_melt = {} K must be > T_ref = {} K", where, m.T_melt, m.T_ref);
  if (m.jc_m > 0.0 && !m.thermal())
    error->all(FLERR, "{}: thermal softening (T_melt, jc_m) needs conductivity and heat_capacity",
               where);
}

void MaterialFile::check_interface(const Interface &f, const std::string &where)
{
  if (f.mu < 0.0) error->all(FLERR, "{}: mu = {} out of range (valid: mu >= 0)", where, f.mu);
  if (f.eta < 0.0)
    error->all(FLERR, "{}: eta = {} out of range (valid: eta >= 0 Pa s/m)", where, f.eta);
  if (!f.bonding) return;
  if (!(f.sigma_link_min > 0.0))
    error->all(FLERR, "{}: sigma_link_min = {} out of range (valid: > 0 Pa)", where,
               f.sigma_link_min);
  if (!(f.sigma_link_max >= f.sigma_link_min))
    error->all(FLERR, "{}: sigma_link_max = {} must be >= sigma_link_min = {}", where,
               f.sigma_link_max, f.sigma_link_min);
  if (!(f.W_min > 0.0) || !(f.W_max > 0.0))
    error->all(FLERR, "{}: W_min = {}, W_max = {} out of range (valid: > 0 J/m^3)", where, f.W_min,
               f.W_max);
  if (f.W_max > f.W_min)
    error->all(FLERR, "{}: W_max = {} must be <= W_min = {} (more pressure, less work)", where,
               f.W_max, f.W_min);
}

/* ---------------------------------------------------------------------- */

int MaterialFile::find_material(const std::string &name) const
{
  for (size_t k = 0; k < materials.size(); ++k)
    if (materials[k].name == name) return static_cast<int>(k);
  return -1;
}

const Interface *MaterialFile::find_interface(const std::string &a, const std::string &b) const
{
  for (const auto &f : interfaces)
    if ((f.name1 == a && f.name2 == b) || (f.name1 == b && f.name2 == a)) return &f;
  return nullptr;
}

/* ---------------------------------------------------------------------- */

std::string MCA_NS::material_text(const std::vector<Material> &materials,
                                  const std::vector<Interface> &interfaces)
{
  std::string t;
  for (const auto &m : materials) {
    t += fmt::format("material {}\nK {:.17g}\nG {:.17g}\ndensity {:.17g}\n", m.name, m.K, m.G,
                     m.density);
    if (m.yield > 0.0) t += fmt::format("yield {:.17g}\nhardening {:.17g}\n", m.yield, m.hardening);
    if (!m.curve.empty()) {
      t += "curve";
      for (double c : m.curve) t += fmt::format(" {:.17g}", c);
      t += "\n";
    }
    if (m.sigma_t > 0.0)
      t += fmt::format("sigma_t {:.17g}\nsigma_c {:.17g}\neps_max {:.17g}\n", m.sigma_t, m.sigma_c,
                       m.eps_max);
    if (m.thermal())
      t += fmt::format("conductivity {:.17g}\nheat_capacity {:.17g}\ntaylor_quinney {:.17g}\n",
                       m.conductivity, m.heat_capacity, m.taylor_quinney);
    if (m.softens())
      t += fmt::format("T_ref {:.17g}\nT_melt {:.17g}\njc_m {:.17g}\n", m.T_ref, m.T_melt, m.jc_m);
    t += fmt::format("rigid {}\nend\n", m.rigid ? "yes" : "no");
  }
  for (const auto &f : interfaces) {
    t += fmt::format("interface {} {}\nmu {:.17g}\neta {:.17g}\nlink_initial {}\n", f.name1,
                     f.name2, f.mu, f.eta, f.link_initial ? "yes" : "no");
    if (f.contact_conductance > 0.0)
      t += fmt::format("contact_conductance {:.17g}\n", f.contact_conductance);
    if (f.bonding)
      t += fmt::format("sigma_link_min {:.17g}\nsigma_link_max {:.17g}\nW_min {:.17g}\n"
                       "W_max {:.17g}\n",
                       f.sigma_link_min, f.sigma_link_max, f.W_min, f.W_max);
    t += "end\n";
  }
  return t;
}

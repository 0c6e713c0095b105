/* -*- c++ -*- ----------------------------------------------------------
   MCA package for LAMMPS: movable cellular automata.
   Material and interface parameters, the material-file parser and writer
   (doc/pair_mca.rst, "Material file").
------------------------------------------------------------------------- */

#ifndef LMP_MCA_MATERIAL_H
#define LMP_MCA_MATERIAL_H

#include "pointers.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {
namespace MCA_NS {

  // One material block. All values in SI units (Pa, kg/m^3, J/m^3).
  struct Material {
    std::string name;
    double E = 0.0, nu = 0.0;     // Young's modulus (Pa), Poisson's ratio
    double K = 0.0, G = 0.0;      // bulk and shear modulus (Pa), derived or given
    double density = 0.0;         // kg/m^3
    double yield = 0.0;           // Pa, initial yield stress; 0 = elastic only
    double hardening = 0.0;       // Pa, d sigma / d eps_pl of the bilinear curve
    std::vector<double> curve;    // (eps_pl, sigma) pairs of a tabulated curve
    double sigma_t = 0.0;         // Pa, tensile strength of a link; 0 = unbreakable
    double sigma_c = 0.0;         // Pa, compressive strength of a link
    double eps_max = 0.0;         // strain for full kinetic debonding
    bool rigid = false;           // non-destructive (the tool)
    // heat (fix mca/thermal): a material takes part when it has conductivity and heat_capacity
    double conductivity = 0.0;      // W/m/K
    double heat_capacity = 0.0;     // J/kg/K
    double taylor_quinney = 0.9;    // fraction of the plastic work that becomes heat
    // Johnson-Cook thermal softening sigma_pl (1 - T*^m), T* = (T - T_ref)/(T_melt - T_ref);
    // off while jc_m = 0
    double T_ref = 293.15, T_melt = 0.0, jc_m = 0.0;    // K, K, -

    bool thermal() const { return conductivity > 0.0 && heat_capacity > 0.0; }
    bool softens() const { return jc_m > 0.0; }

    double lambda() const { return K - 2.0 * G / 3.0; }
    double p_modulus() const { return K + 4.0 * G / 3.0; }
  };

  // One interface block: parameters of pairs between two materials.
  struct Interface {
    std::string name1, name2;
    double mu = 0.0;                     // Coulomb friction coefficient of unlinked contact
    double eta = 0.0;                    // viscous friction, Pa s/m
    double sigma_link_min = 0.0;         // Pa, compression needed to bond
    double sigma_link_max = 0.0;         // Pa
    double W_min = 0.0;                  // J/m^3, plastic work for full bonding at sigma_link_min
    double W_max = 0.0;                  // J/m^3, plastic work for full bonding at sigma_link_max
    bool link_initial = false;           // touching pairs of different types start linked
    bool bonding = false;                // true when the bonding keys were given
    double contact_conductance = 0.0;    // W/m^2/K, heat transfer of a closed contact part
  };

  // the materials and interfaces as material-file text, exact to 17 digits (the restart
  // files keep the materials so; MaterialFile::parse reads it back)
  std::string material_text(const std::vector<Material> &materials,
                            const std::vector<Interface> &interfaces);

  class MaterialFile : protected Pointers {
   public:
    MaterialFile(LAMMPS *lmp, const std::string &style) : Pointers(lmp), style(style) {}

    // read on rank 0 with PotentialFileReader, broadcast, parse and check everywhere
    void read(const std::string &filename);
    // parse text that was already read (used by read() and by the parser tests)
    void parse(const std::string &text, const std::string &filename);

    int find_material(const std::string &name) const;    // -1 if absent
    const Interface *find_interface(const std::string &a, const std::string &b) const;

    std::vector<Material> materials;
    std::vector<Interface> interfaces;

   private:
    std::string style;
    void check_material(Material &m, const std::string &where);
    void check_interface(const Interface &f, const std::string &where);
  };

}    // namespace MCA_NS
}    // namespace LAMMPS_NS

#endif

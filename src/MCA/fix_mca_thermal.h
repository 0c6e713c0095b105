/* -*- c++ -*- ----------------------------------------------------------
   MCA package for LAMMPS: fix mca/thermal, the temperatures of the automata
   (doc/fix_mca_thermal.rst). The fix parses its keywords, enables pair mca's
   ThermalModel (mca_thermal.h: conductance, heat capacity, sources, softening) and
   integrates LAMMPS's per-atom temperature each step from the pairs' heat flow,
   the step's dissipation and its boundaries; it tallies the heat.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(mca/thermal,FixMCAThermal);
// clang-format on
#else

#ifndef LMP_FIX_MCA_THERMAL_H
#define LMP_FIX_MCA_THERMAL_H

#include "fix.h"

#include <vector>

namespace LAMMPS_NS {

class FixMCAThermal : public Fix {
 public:
  FixMCAThermal(class LAMMPS *, int, char **);
  ~FixMCAThermal() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void end_of_step() override;
  void post_run() override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  double memory_usage() override;

 private:
  class PairMCA *pair;
  double T0;
  struct Boundary {
    int group, groupbit;
    double h, T_inf;    // W/m^2/K, K
  };
  struct Held {
    int group, groupbit;
    double T;    // K
  };
  std::vector<Boundary> boundaries;
  std::vector<Held> held;
  std::vector<int> rigid;    // per type: the tool's material
  int on[4];                 // the dissipation channels that heat (MCA_NS::Dissipation)
  int started;               // T0 applied (kept in the restart file)
  int warned;                // the melting warning was given
  int soften;                // the materials' Johnson-Cook softening applies (keyword softening)

  // this rank's heat tallies (J) since the start; rank 0 holds the restart file's totals
  enum { H_PLAS, H_FRIC, H_FRAC, H_VISC, H_COLD, H_LOST, H_TOOL, NTALLY };
  double tally[NTALLY];

  int nmax;
  double *q, *surf, *csum;    // the stability check's heat flow, face vectors, conductance sums

  void grow();
  void check_stability();
  bool is_held(int i, double &T) const;
  bigint molten() const;
  void check_melting();
};

}    // namespace LAMMPS_NS

#endif
#endif

/* -*- c++ -*- ----------------------------------------------------------
   MCA package for LAMMPS: compute mca/energy, the energy balance's terms of pair mca:
   the stored elastic energy and the work of each dissipation channel
   (doc/compute_mca_energy.rst).
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(mca/energy,ComputeMCAEnergy);
// clang-format on
#else

#ifndef LMP_COMPUTE_MCA_ENERGY_H
#define LMP_COMPUTE_MCA_ENERGY_H

#include "compute.h"

namespace LAMMPS_NS {

class ComputeMCAEnergy : public Compute {
 public:
  ComputeMCAEnergy(class LAMMPS *, int, char **);
  void init() override;
  void compute_vector() override;

 private:
  class PairMCA *pair;
  double values[6];
};

}    // namespace LAMMPS_NS

#endif
#endif

/* -*- c++ -*- ----------------------------------------------------------
   MCA package for LAMMPS: compute mca/atom, per-automaton output by name.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(mca/atom,ComputeMCAAtom);
// clang-format on
#else

#ifndef LMP_COMPUTE_MCA_ATOM_H
#define LMP_COMPUTE_MCA_ATOM_H

#include "compute.h"

#include <vector>

namespace LAMMPS_NS {

class ComputeMCAAtom : public Compute {
 public:
  ComputeMCAAtom(class LAMMPS *, int, char **);
  ~ComputeMCAAtom() override;
  void init() override;
  void compute_peratom() override;
  double memory_usage() override;

 private:
  std::vector<int> columns;
  int nmax;
  double *vector;
  double **array;
  class PairMCA *pair;
  double value(int i, int column) const;
};

}    // namespace LAMMPS_NS

#endif
#endif

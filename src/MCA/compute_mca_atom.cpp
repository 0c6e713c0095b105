/* ----------------------------------------------------------------------
   MCA package for LAMMPS: compute mca/atom (doc/compute_mca_atom.rst).
   compute ID group mca/atom name name ...
------------------------------------------------------------------------- */

#include "compute_mca_atom.h"

#include "atom.h"
#include "error.h"
#include "force.h"
#include "mca_kernel.h"
#include "memory.h"
#include "pair_mca.h"
#include "update.h"

#include <cstring>

using namespace LAMMPS_NS;
using namespace MCA_NS;

namespace {
enum Column {
  SXX,
  SYY,
  SZZ,
  SXY,
  SXZ,
  SYZ,
  SEQ,
  SMEAN,
  EPS_EQ,
  EPL,
  WPL,
  DW,
  NLINK,
  NCONTACT,
  DAMAGE,
  MATERIAL,
  WPLAS,
  WFRIC,
  WFRAC,
  WVISC,
  TEMP,
  NCOLUMNS
};
const char *const names[NCOLUMNS] = {"sxx",   "syy",      "szz",    "sxy",      "sxz",   "syz",
                                     "seq",   "smean",    "eps_eq", "epl",      "wpl",   "dw",
                                     "nlink", "ncontact", "damage", "material", "wplas", "wfric",
                                     "wfrac", "wvisc",    "temp"};
}    // namespace

/* ---------------------------------------------------------------------- */

ComputeMCAAtom::ComputeMCAAtom(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), nmax(0), vector(nullptr), array(nullptr), pair(nullptr)
{
  if (narg < 4) error->all(FLERR, "Compute mca/atom: give at least one column name");
  for (int iarg = 3; iarg < narg; iarg++) {
    int c = 0;
    while (c < NCOLUMNS && strcmp(arg[iarg], names[c]) != 0) c++;
    if (c == NCOLUMNS)
      error->all(FLERR,
                 "Compute mca/atom: unknown name {} (valid: sxx syy szz sxy sxz syz seq smean "
                 "eps_eq epl wpl dw nlink ncontact damage material wplas wfric wfrac wvisc "
                 "temp)",
                 arg[iarg]);
    columns.push_back(c);
  }
  peratom_flag = 1;
  size_peratom_cols = (columns.size() == 1) ? 0 : static_cast<int>(columns.size());
}

ComputeMCAAtom::~ComputeMCAAtom()
{
  memory->destroy(vector);
  memory->destroy(array);
}

/* ---------------------------------------------------------------------- */

void ComputeMCAAtom::init()
{
  pair = dynamic_cast<PairMCA *>(force->pair_match("^mca", 0));
  if (!pair) error->all(FLERR, "Compute mca/atom requires pair_style mca");
  for (int c : columns)
    if (c == EPS_EQ) pair->request_strain();
}

/* ---------------------------------------------------------------------- */

double ComputeMCAAtom::value(int i, int column) const
{
  double **s = pair->store();
  if (!s) return 0.0;
  const double *si = s[i];
  switch (column) {
    case SXX:
    case SYY:
    case SZZ:
    case SXY:
    case SXZ:
    case SYZ:
      return si[S_SIGMA + column];
    case SEQ:
      return von_mises(&si[S_SIGMA]);
    case SMEAN:
      return tensor_mean(&si[S_SIGMA]);
    case EPS_EQ:
      return si[S_EPSEQ];
    case EPL:
      return si[S_EPL];
    case WPL:
      return si[S_WPL];
    case DW:
      return si[S_DW];
    case NLINK:
      return si[S_NLINK];
    case NCONTACT:
      return si[S_NCONTACT];
    case DAMAGE:
      return (si[S_AREA0] > 0.0) ? 1.0 - si[S_AREA] / si[S_AREA0] : 0.0;
    case MATERIAL:
      return pair->material_of_type(atom->type[i]);
    case WPLAS:
    case WFRIC:
    case WFRAC:
    case WVISC:
      return pair->dissipation()[i][W_PLAS + (column - WPLAS)];
    case TEMP:    // LAMMPS's per-atom temperature (fix mca/thermal), 0 K without it
      return atom->temperature_flag ? atom->temperature[i] : 0.0;
    default:
      return 0.0;
  }
}

void ComputeMCAAtom::compute_peratom()
{
  invoked_peratom = update->ntimestep;
  if (atom->nmax > nmax) {
    nmax = atom->nmax;
    if (size_peratom_cols == 0) {
      memory->destroy(vector);
      memory->create(vector, nmax, "mca/atom:vector");
      vector_atom = vector;
    } else {
      memory->destroy(array);
      memory->create(array, nmax, size_peratom_cols, "mca/atom:array");
      array_atom = array;
    }
  }
  if (pair) pair->current_store();    // nlink, ncontact, damage: made on demand, collective
  const int *mask = atom->mask;
  const int ncol = static_cast<int>(columns.size());
  for (int i = 0; i < atom->nlocal; i++) {
    const bool in = mask[i] & groupbit;
    for (int c = 0; c < ncol; c++) {
      const double val = in ? value(i, columns[c]) : 0.0;
      if (size_peratom_cols == 0)
        vector[i] = val;
      else
        array[i][c] = val;
    }
  }
}

double ComputeMCAAtom::memory_usage()
{
  return static_cast<double>(nmax) * (size_peratom_cols ? size_peratom_cols : 1) * sizeof(double);
}

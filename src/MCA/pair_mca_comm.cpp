/* ----------------------------------------------------------------------
   MCA package for LAMMPS: pair mca's communication. Each stage is described where
   it happens by the per-atom fields it carries (CommStage); the pack and unpack
   functions move exactly those fields, in order, per atom.
------------------------------------------------------------------------- */

#include "pair_mca.h"

#include "comm.h"
#include "error.h"
#include "timer.h"

using namespace LAMMPS_NS;

int PairMCA::CommStage::size() const
{
  int n = 0;
  for (int f = 0; f < nfield; f++) n += field[f].width;
  return n;
}

// LAMMPS's buffers hold comm_forward / comm_reverse values per atom: a wider stage would
// overrun them
void PairMCA::forward(const CommStage &stage)
{
  comm_now = stage;
  if (stage.size() > comm_forward)
    error->one(FLERR, "Pair style mca: forward stage of {} values exceeds comm_forward {}",
               stage.size(), comm_forward);
  if (in_compute) timer->stamp(Timer::PAIR);
  comm->forward_comm(this, stage.size());
  if (in_compute) timer->stamp(Timer::COMM);
}

void PairMCA::reverse(const CommStage &stage)
{
  comm_now = stage;
  if (stage.size() > comm_reverse)
    error->one(FLERR, "Pair style mca: reverse stage of {} values exceeds comm_reverse {}",
               stage.size(), comm_reverse);
  if (in_compute) timer->stamp(Timer::PAIR);
  comm->reverse_comm(this, stage.size());
  if (in_compute) timer->stamp(Timer::COMM);
}

// true where any rank has it true (a reduction, billed to Comm as the stages are)
bool PairMCA::any_rank(bool mine)
{
  int any = mine ? 1 : 0, any_all = 0;
  if (in_compute) timer->stamp(Timer::PAIR);
  MPI_Allreduce(&any, &any_all, 1, MPI_INT, MPI_MAX, world);
  if (in_compute) timer->stamp(Timer::COMM);
  return any_all != 0;
}

/* ---------------------------------------------------------------------- */

int PairMCA::pack_forward_comm(int n, int *list_, double *buf, int /*pbc_flag*/, int * /*pbc*/)
{
  int m = 0;
  for (int k = 0; k < n; k++)
    for (int f = 0; f < comm_now.nfield; f++) {
      const int w = comm_now.field[f].width;
      const double *row = comm_now.field[f].base + static_cast<size_t>(w) * list_[k];
      for (int c = 0; c < w; c++) buf[m++] = row[c];
    }
  return m;
}

void PairMCA::unpack_forward_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++)
    for (int f = 0; f < comm_now.nfield; f++) {
      const int w = comm_now.field[f].width;
      double *row = comm_now.field[f].base + static_cast<size_t>(w) * i;
      for (int c = 0; c < w; c++) row[c] = buf[m++];
    }
}

int PairMCA::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++)
    for (int f = 0; f < comm_now.nfield; f++) {
      const int w = comm_now.field[f].width;
      const double *row = comm_now.field[f].base + static_cast<size_t>(w) * i;
      for (int c = 0; c < w; c++) buf[m++] = row[c];
    }
  return m;
}

// the ghosts' shares are added to the owners' (a max stage keeps the larger value)
void PairMCA::unpack_reverse_comm(int n, int *list_, double *buf)
{
  int m = 0;
  for (int k = 0; k < n; k++)
    for (int f = 0; f < comm_now.nfield; f++) {
      const int w = comm_now.field[f].width;
      double *row = comm_now.field[f].base + static_cast<size_t>(w) * list_[k];
      for (int c = 0; c < w; c++) {
        const double v = buf[m++];
        if (comm_now.max)
          row[c] = (v > row[c]) ? v : row[c];
        else
          row[c] += v;
      }
    }
}

// Test helpers for the MCA package: a LAMMPS instance on a communicator, driven through the
// C++ API and the library interface.
#ifndef MCA_TEST_H
#define MCA_TEST_H

#include "exceptions.h"
#include "input.h"
#include "lammps.h"
#include "library.h"
#include "variable.h"

#include <gtest/gtest.h>
#include <mpi.h>

#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

namespace mca_test {

// directory of the repository (set by CMake) for potentials/ and examples/
inline std::string repo_dir() { return MCA_REPO_DIR; }
inline std::string potential(const std::string &name) { return repo_dir() + "/potentials/" + name; }

// a double as LAMMPS input text, exact
inline std::string num(double v)
{
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}

class Sim {
 public:
  explicit Sim(MPI_Comm comm = MPI_COMM_WORLD, const std::vector<std::string> &extra = {})
  {
    std::vector<std::string> args = {"lmp", "-nocite"};
    if (!std::getenv("MCA_TEST_VERBOSE")) {
      args.insert(args.end(), {"-log", "none", "-screen", "none"});
    }
    args.insert(args.end(), extra.begin(), extra.end());
    std::vector<char *> argv;
    for (auto &a : args) argv.push_back(const_cast<char *>(a.c_str()));
    lmp = new LAMMPS_NS::LAMMPS(static_cast<int>(argv.size()), argv.data(), comm);
  }
  ~Sim() { delete lmp; }
  Sim(const Sim &) = delete;
  Sim &operator=(const Sim &) = delete;

  // one or several commands (newline separated)
  void cmd(const std::string &text) { lammps_commands_string(lmp, text.c_str()); check(); }
  // a command that must fail: returns the error message ("" if it did not fail)
  std::string error_of(const std::string &text)
  {
    try {
      for (const auto &line : split(text)) lmp->input->one(line);
    } catch (LAMMPS_NS::LAMMPSException &e) {
      return e.what();
    }
    return "";
  }
  double eval(const std::string &expr)
  {
    return lmp->input->variable->compute_equal(expr);
  }
  // per-atom quantity ordered by atom ID, gathered on every rank
  std::vector<double> gather(const std::string &name, int count = 1)
  {
    const auto natoms = static_cast<size_t>(lammps_get_natoms(lmp));
    std::vector<double> data(natoms * count);
    lammps_gather(lmp, name.c_str(), 1, count, data.data());
    return data;
  }
  LAMMPS_NS::LAMMPS *lmp;

 private:
  static std::vector<std::string> split(const std::string &text)
  {
    std::vector<std::string> out;
    size_t start = 0;
    while (start <= text.size()) {
      size_t end = text.find('\n', start);
      if (end == std::string::npos) end = text.size();
      out.push_back(text.substr(start, end - start));
      start = end + 1;
    }
    return out;
  }
  void check()
  {
    if (lammps_has_error(lmp)) {
      char buf[2048];
      lammps_get_last_error_message(lmp, buf, sizeof(buf));
      throw std::runtime_error(std::string("LAMMPS error: ") + buf);
    }
  }
};

inline int world_rank()
{
  int me;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  return me;
}
inline int world_size()
{
  int n;
  MPI_Comm_size(MPI_COMM_WORLD, &n);
  return n;
}

// A 2D hexagonal block: nx automata per row, ny rows, nearest distance d (m).
inline std::string hex_block_2d(int nx, int ny, double d, const std::string &boundary = "s s p")
{
  return "units si\ndimension 2\nboundary " + boundary +
      "\natom_style sphere\natom_modify map array\ncomm_modify vel yes\n"
      "lattice hex " + std::to_string(d) +
      "\nregion box block 0 " + std::to_string(nx) + " 0 " + std::to_string(ny / 2.0) +
      " -0.5 0.5\ncreate_box 2 box\ncreate_atoms 1 box\nreset_atoms id sort yes\nset type 1 diameter " +
      std::to_string(d) + "\n";
}

// A 3D fcc block of nx x ny x nz cubic cells, nearest distance d (m).
inline std::string fcc_block_3d(int nx, int ny, int nz, double d,
                                const std::string &boundary = "s s s")
{
  const double a = d * 1.4142135623730951;
  return "units si\ndimension 3\nboundary " + boundary +
      "\natom_style sphere\natom_modify map array\ncomm_modify vel yes\n"
      "lattice fcc " + std::to_string(a) +
      "\nregion box block 0 " + std::to_string(nx) + " 0 " + std::to_string(ny) + " 0 " +
      std::to_string(nz) + "\ncreate_box 2 box\ncreate_atoms 1 box\nreset_atoms id sort yes\nset type 1 diameter " +
      std::to_string(d) + "\n";
}

}    // namespace mca_test

#endif

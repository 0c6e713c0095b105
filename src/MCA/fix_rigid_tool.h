/* -*- c++ -*- ----------------------------------------------------------
   MCA package for LAMMPS: fix rigid-tool, a rigid, non-destructive tool made of
   automata that translates and rotates with prescribed, exact kinematics
   (doc/fix_rigid_tool.rst).
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(rigid-tool,FixRigidTool);
// clang-format on
#else

#ifndef LMP_FIX_RIGID_TOOL_H
#define LMP_FIX_RIGID_TOOL_H

#include "fix.h"

#include <string>

namespace LAMMPS_NS {

class FixRigidTool : public Fix {
 public:
  FixRigidTool(class LAMMPS *, int, char **);
  ~FixRigidTool() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void initial_integrate(int) override;
  void final_integrate() override;
  void post_force(int) override;
  double compute_vector(int) override;
  void *extract(const char *, int &) override;

  void write_restart(FILE *) override;
  void restart(char *) override;
  double memory_usage() override;
  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int maxsize_restart() override;
  int size_restart(int) override;

  // exact rigid motion at time t after the fix was defined: centre c, rotation R (row
  // major 3x3), velocity V and rotation rate W of the centre (ramped)
  void motion(double t, double *c, double *R, double *V, double *W) const;

 private:
  double c0[3], vel[3], omg[3];    // centre at definition (m), velocity (m/s), omega (rad/s,
                                   // tilted)
  double omg_raw[3];               // omega as given (before the tilt)
  double ramp;                     // s, linear ramp of vel and omega from 0 (0: none)
  double t_origin;                 // simulation time at definition (s)
  double **xbody;                  // per atom: position - centre, tilted (m)
  double out[13];             // F(3), T(3), power, work, centre(3), axial force, spindle torque
  double work, power_prev;    // cumulative work of [7] (J), last power (W)

  // tilt: the tool turned by an angle about an axis through its centre once, at the first
  // run (Rtilt; tilted is restarted); the spindle axis is z turned by it
  double Rtilt[9], spindle[3];
  int tilt_pending;

  // a motion program: rates that are equal-style variables of time (vname[k] non-empty),
  // integrated step by step with the midpoint rule from the state (cc, qc) at tstate
  std::string vname[6];
  int vindex[6];
  bool program;
  double cc[3], qc[4], tstate;    // centre (m), rotation quaternion (w x y z), time (s)
  double cp[3], qp[4];            // the state before the last step (the chord)
  double spin_step[3];            // the rotation rate of the last step (rad/s)

  double elapsed() const;
  double progress(double t) const;               // D(t), the integral of the ramp's rate fraction
  double axis(double *u) const;                  // |omega| and its unit axis
  void rates(double t, double *V, double *W);    // the rates at time t (ramped, tilted)
  void state(double t, double *c, double *R, double *V, double *W);    // centre, rotation, rates
  void advance();                    // program: the state from t - dt to t (midpoint rule)
  void set_state(bool positions);    // x (if positions), v, omega of the tool atoms now
  void set_chord_state();            // x now, v and spin: the chord of the last step
  void place(double *x, const double *c, const double *r) const;
  void apply_tilt();    // the tool's automata turned by the tilt, once
  void tally();         // force and torque on the tool, power and work
};

}    // namespace LAMMPS_NS

#endif
#endif

// LAMMPS-in-the-loop tests of the power-law viscosity of pair sph/quintic/viscous and
// sph-dem/coupled (issue 19): n = 1 is the Newtonian form bitwise, mu_eff follows the law at an
// exact strain rate, the bounds hold at rest, the time-step limits use the stiffest viscosity,
// restart keeps the law, and bad input gives clear errors.

#include "lammps_fixture.h"

#include "atom.h"
#include "force.h"
#include "pair.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using SPHDEMTest::error_of;
using SPHDEMTest::Lammps;

namespace {

// a 2D periodic square lattice, spacing 1 mm, rho0 = 1000, c0 = 10, h = dx; law: the pair_coeff
// tail after "rho0 c0 mu h" (e.g. "powerlaw 0.5 0.1 100")
std::vector<std::string> lattice(int n, const std::string &pairstyle, double mu,
                                 const std::string &law, const std::string &newton = "on")
{
  const double dx = 1.0e-3;
  return {"units si",
          "dimension 2",
          "newton " + newton,
          "atom_style sph",
          "boundary p p p",
          "comm_modify vel yes",
          "neighbor 3.0e-4 bin",
          fmt::format("region box block 0 {} 0 {} -5e-4 5e-4", n * dx, n * dx),
          "create_box 1 box",
          fmt::format("lattice sq {} origin 0.5 0.5 0", dx),
          "create_atoms 1 box",
          fmt::format("mass 1 {}", 1000.0 * dx * dx),
          "set group all sph/rho 1000.0",
          "pair_style " + pairstyle,
          fmt::format("pair_coeff 1 1 1000.0 10.0 {} {} {}", mu, dx, law)};
}

struct State {
  std::vector<double> f, drho;
};

State forces(const std::vector<std::string> &deck, const std::string &velocity)
{
  Lammps L;
  L.cmds(deck);
  L.cmd(velocity);
  L.cmd("variable rnoise atom 1000.0*(1.0+1.0e-3*normal(0.0,1.0,1234))");
  L.cmd("set group all sph/rho v_rnoise");
  L.cmd("run 0 post no");
  State s;
  for (int i = 0; i < L.atom()->nlocal; i++) {
    s.f.push_back(L.atom()->f[i][0]);
    s.f.push_back(L.atom()->f[i][1]);
    s.drho.push_back(L.atom()->drho[i]);
  }
  return s;
}

// the forces (fx, fy of every atom, in atom order) on a 10 x 10 periodic lattice at uniform
// density rho (p < 0 below rho0 = 1000) with atom 45 displaced by 0.05 dx along x, with the pair
// style keywords kw
std::vector<double> forces_displaced(double rho, const std::string &kw)
{
  Lammps L;
  auto deck = lattice(10, "sph/quintic/viscous " + kw, 1e-3, "");
  deck.insert(deck.begin() + 4, "atom_modify map array");
  L.cmds(deck);
  L.cmd(fmt::format("set group all sph/rho {}", rho));
  L.cmd("group one id 45");
  L.cmd("displace_atoms one move 5e-5 0 0 units box");
  L.cmd("run 0 post no");
  std::vector<double> f(2 * L.atom()->nlocal);
  for (int i = 0; i < L.atom()->nlocal; i++) {
    f[2 * (L.atom()->tag[i] - 1)] = L.atom()->f[i][0];
    f[2 * (L.atom()->tag[i] - 1) + 1] = L.atom()->f[i][1];
  }
  return f;
}

// the displaced atom's fx, and the total force (px, py)
std::vector<double> force_on_displaced(double rho, const std::string &kw)
{
  const auto f = forces_displaced(rho, kw);
  double px = 0.0, py = 0.0;
  for (size_t k = 0; k < f.size(); k += 2) {
    px += f[k];
    py += f[k + 1];
  }
  return {f[2 * 44], px, py};
}

}    // namespace

// n = 1 with bounds around K is the Newtonian material: the same forces and rates bitwise, with
// and without the stabiliser (whose per-atom form the power law takes), newton on and off
TEST(Rheology, FlowIndexOneIsNewtonianBitwise)
{
  const std::string vel = "velocity all create 1.0e20 4928459 dist gaussian mom yes";
  for (const char *stab : {"1", "0"})
    for (const char *newton : {"on", "off"}) {
      const std::string ps = std::string("sph/quintic/viscous stabilize ") + stab;
      const State a = forces(lattice(12, ps, 2.5, "", newton), vel);
      const State b = forces(lattice(12, ps, 2.5, "powerlaw 1 0.5 10", newton), vel);
      EXPECT_EQ(a.f, b.f) << "stabilize " << stab << " newton " << newton;
      EXPECT_EQ(a.drho, b.drho) << "stabilize " << stab << " newton " << newton;
    }
  // and in sph-dem/coupled
  const State a = forces(lattice(12, "sph-dem/coupled", 2.5, ""), vel);
  const State b = forces(lattice(12, "sph-dem/coupled", 2.5, "powerlaw 1 0.5 10"), vel);
  EXPECT_EQ(a.f, b.f);
}

// a linear velocity field: every particle has the same, exact strain rate (the lattice moment
// m0 of test_lammps_sph_pair is 1 to 1e-3), so mu_eff = K eII^(n-1) with eII from the field:
// pure shear v = (e x, -e y) has eII = |e|, simple shear v = (g y, 0) has eII = |g|/2
TEST(Rheology, EffectiveViscosityFollowsTheLaw)
{
  struct Case {
    const char *field;
    double eII;
  };
  const double e = 0.8, g = 1.5;
  for (double n : {0.5, 3.0})
    for (const Case &c : {Case{"pure", e}, Case{"simple", g / 2.0}}) {
      const double K = 2.0;
      Lammps L;
      L.cmds(lattice(16, "sph/quintic/viscous", K, fmt::format("powerlaw {} 1e-6 1e6", n)));
      if (std::string(c.field) == "pure") {
        L.cmd(fmt::format("variable vx atom {}*(x-0.008)", e));
        L.cmd(fmt::format("variable vy atom {}*(y-0.008)", -e));
      } else {
        L.cmd(fmt::format("variable vx atom {}*(y-0.008)", g));
        L.cmd("variable vy atom 0.0");
      }
      L.cmd("velocity all set v_vx v_vy 0.0");
      L.cmd("run 0 post no");
      int ncol = -1;
      auto *mu = (double *) L.lmp->force->pair->extract_peratom("viscosity", ncol);
      ASSERT_NE(mu, nullptr);
      EXPECT_EQ(ncol, 0);
      const double expect = K * std::pow(c.eII, n - 1.0);
      // away from the periodic seam, where the linear field jumps
      int checked = 0;
      for (int i = 0; i < L.atom()->nlocal; i++) {
        const double *x = L.atom()->x[i];
        if (std::fabs(x[0] - 0.008) > 0.004 || std::fabs(x[1] - 0.008) > 0.004) continue;
        // the strain rate is m0 times the exact one: mu_eff within (n-1) 1e-3
        EXPECT_NEAR(mu[i] / expect, 1.0, 2e-3 * std::fabs(n - 1.0)) << c.field << " n " << n;
        checked++;
      }
      EXPECT_GT(checked, 20);
    }
}

// at rest the law is at its bounds: mu_max for n < 1, mu_min for n > 1; the viscous time-step
// limit uses max(1, n) mu_eff (the law's tangent)
TEST(Rheology, BoundsAtRestAndTheStiffestViscosityInTheLimit)
{
  for (double n : {0.5, 3.0}) {
    const double mumin = 0.5, mumax = 20.0;
    Lammps L;
    L.cmds(
        lattice(8, "sph/quintic/viscous", 2.0, fmt::format("powerlaw {} {} {}", n, mumin, mumax)));
    L.cmd("fix int all sph/predcorr check none");
    L.cmd("timestep 1e-7");
    L.cmd("run 0 post no");
    int ncol = -1;
    auto *mu = (double *) L.lmp->force->pair->extract_peratom("viscosity", ncol);
    ASSERT_NE(mu, nullptr);
    const double bound = n < 1.0 ? mumax : mumin;
    for (int i = 0; i < L.atom()->nlocal; i++) EXPECT_EQ(mu[i], bound) << "n " << n;
    // rule of thumb 0.125 h^2 rho / mu_stiff, mu_stiff = max(1, n) mu_eff
    const double stiff = (n > 1.0 ? n : 1.0) * bound;
    const double rule = 0.125 * 1e-6 * 1000.0 / stiff;
    EXPECT_NEAR(L.eval("f_int[2]"), rule, 1e-12 * rule) << "n " << n;
  }
}

// limits derived on a power-law fluid in uniform shear: the operator is linearised at frozen
// viscosities n mu_eff (n > 1), so the derived limit is the one of a Newtonian fluid of that
// viscosity, to round-off; the run's state is as it was
TEST(Rheology, DerivedLimitIsTheNewtonianOneAtTheTangentViscosity)
{
  const double n = 3.0, K = 2.0, e = 0.8;
  const double mueff = K * std::pow(e, n - 1.0);
  auto run = [&](const std::string &law, double mu, std::vector<double> *state) {
    Lammps L;
    L.cmds(lattice(12, "sph/quintic/viscous", mu, law));
    L.cmd(fmt::format("variable vx atom {}*(x-0.006)", e));
    L.cmd(fmt::format("variable vy atom {}*(y-0.006)", -e));
    L.cmd("velocity all set v_vx v_vy 0.0");
    L.cmd("fix int all sph/predcorr check none limits derived lanczos 150");
    L.cmd("timestep 1e-7");
    L.cmd("run 0 post no");
    if (state)
      for (int i = 0; i < L.atom()->nlocal; i++) {
        state->push_back(L.atom()->f[i][0]);
        state->push_back(L.atom()->f[i][1]);
        state->push_back(L.atom()->drho[i]);
      }
    return L.eval("f_int[10]");
  };
  // the linear field jumps at the periodic seam, so the bounds pin mu_eff to mueff everywhere
  // (mu_min = mu_max = the law's value in the bulk): what is tested is the frozen, tangent-scaled
  // operator
  const std::string law = fmt::format("powerlaw {} {} {}", n, mueff, mueff);
  std::vector<double> with, without;
  const double pl = run(law, K, &with);
  const double newt = run("", n * mueff, nullptr);
  EXPECT_NEAR(pl / newt, 1.0, 1e-9);
  // and the power-law state is the same with and without the Lanczos steps
  {
    Lammps L;
    L.cmds(lattice(12, "sph/quintic/viscous", K, law));
    L.cmd(fmt::format("variable vx atom {}*(x-0.006)", e));
    L.cmd(fmt::format("variable vy atom {}*(y-0.006)", -e));
    L.cmd("velocity all set v_vx v_vy 0.0");
    L.cmd("fix int all sph/predcorr check none");
    L.cmd("timestep 1e-7");
    L.cmd("run 0 post no");
    for (int i = 0; i < L.atom()->nlocal; i++) {
      without.push_back(L.atom()->f[i][0]);
      without.push_back(L.atom()->f[i][1]);
      without.push_back(L.atom()->drho[i]);
    }
  }
  EXPECT_EQ(with, without);
}

// write_restart / read_restart keeps the law: the restarted run has the same mu_eff
TEST(Rheology, RestartKeepsTheLaw)
{
  const std::string file = "sphdem_test_rheology.restart";
  const std::string vel = "velocity all create 1.0e20 4928459 dist gaussian mom yes";
  std::vector<double> before, after;
  {
    Lammps L;
    L.cmds(lattice(8, "sph/quintic/viscous", 2.0, "powerlaw 0.4 0.1 30 gamma 5 yield 0.5 3.0"));
    L.cmd(vel);
    L.cmd("run 0 post no");
    int ncol = 0;
    auto *mu = (double *) L.lmp->force->pair->extract_peratom("viscosity", ncol);
    ASSERT_NE(mu, nullptr);
    for (int i = 0; i < L.atom()->nlocal; i++) before.push_back(mu[i]);
    L.cmd("write_restart " + file);
  }
  {
    Lammps L;
    L.cmd("read_restart " + file);
    L.cmd("comm_modify vel yes");
    L.cmd("run 0 post no");
    int ncol = 0;
    auto *mu = (double *) L.lmp->force->pair->extract_peratom("viscosity", ncol);
    ASSERT_NE(mu, nullptr);
    for (int i = 0; i < L.atom()->nlocal; i++) after.push_back(mu[i]);
  }
  std::remove(file.c_str());
  EXPECT_EQ(before, after);
}

TEST(Rheology, BadInputGivesClearErrors)
{
  struct Bad {
    const char *law, *style, *expect;
  };
  const std::vector<Bad> cases = {
      {"powerlaw 0 0.1 10", "sph/quintic/viscous", "flow index n must be > 0"},
      {"powerlaw -1 0.1 10", "sph/quintic/viscous", "flow index n must be > 0"},
      {"powerlaw 0.5 -1 10", "sph/quintic/viscous", "mu_min must be >= 0"},
      {"powerlaw 0.5 10 1", "sph/quintic/viscous", "mu_max must be finite, > 0 and >= mu_min"},
      {"powerlaw 0.5 0 0", "sph/quintic/viscous", "mu_max must be finite, > 0"},
      {"powerlaw 0.5 0.1", "sph/quintic/viscous",
       "Illegal pair_coeff sph/quintic/viscous powerlaw"},
      {"powerlaw 0.5 0.1 10", "sph/quintic/viscous viscosity morris",
       "a powerlaw material needs viscosity full"},
      {"gamma 7 foo", "sph/quintic/viscous", "Unknown pair_coeff sph/quintic/viscous keyword foo"},
      {"yield 1 10", "sph/quintic/viscous", "yield needs powerlaw n mu_min mu_max"},
      {"powerlaw 1 0.1 10 yield -1 10", "sph/quintic/viscous", "yield: tau_y must be >= 0"},
      {"powerlaw 1 0.1 10 yield 1 0", "sph/quintic/viscous", "the regularisation m must be > 0"},
      {"powerlaw 1 0.1 10 yield 1", "sph/quintic/viscous",
       "Illegal pair_coeff sph/quintic/viscous yield"},
  };
  for (const auto &c : cases) {
    auto deck = lattice(4, c.style, 1.0, c.law);
    deck.push_back("run 0 post no");
    const std::string err = error_of(deck);
    EXPECT_NE(err.find(c.expect), std::string::npos) << c.law << ": got '" << err << "'";
  }
  // K = 0 with a power law
  auto deck = lattice(4, "sph/quintic/viscous", 0.0, "powerlaw 0.5 0.1 10");
  EXPECT_NE(error_of(deck).find("consistency K (the mu column) must be > 0"), std::string::npos);
  // 'viscosity' of fix pair with Newtonian materials only: fix pair's own error, no crash
  deck = lattice(4, "sph/quintic/viscous", 1.0, "");
  deck.push_back("fix mu all pair 1 sph/quintic/viscous viscosity 0");
  deck.push_back("dump d all custom 1 /dev/null id f_mu");
  deck.push_back("run 1 post no");
  EXPECT_NE(error_of(deck).find("Fix pair cannot extract property viscosity"), std::string::npos);
}

// artificial_stress eps dp (Monaghan 2000): one particle displaced from its lattice site in a fluid
// under uniform tension is pulled further (the tensile instability) without the term, pushed back
// with it; under compression the term is off (bitwise the same force); eps 0 is the paper's form
// bitwise; momentum is conserved
TEST(Rheology, ArtificialStressActsInTensionOnly)
{
  const auto tens0 = force_on_displaced(990.0, "");
  const auto tens = force_on_displaced(990.0, "artificial_stress 0.2 1e-3");
  const auto comp0 = force_on_displaced(1010.0, "");
  const auto comp = force_on_displaced(1010.0, "artificial_stress 0.2 1e-3");
  const auto off = force_on_displaced(990.0, "artificial_stress 0 1e-3");
  EXPECT_GT(tens0[0], 0.0) << "tension pulls the displaced particle further";
  EXPECT_LT(tens[0], 0.0) << "the artificial stress pushes it back";
  EXPECT_LT(comp0[0], 0.0) << "compression pushes it back";
  EXPECT_EQ(comp[0], comp0[0]) << "no term under compression";
  EXPECT_EQ(off[0], tens0[0]) << "eps 0 is the paper's form";
  const double fscale = std::fabs(tens0[0]);
  EXPECT_NEAR(tens[1], 0.0, 1e-12 * fscale) << "momentum";
  EXPECT_NEAR(tens[2], 0.0, 1e-12 * fscale) << "momentum";
}

TEST(Rheology, ArtificialStressBadInput)
{
  struct Bad {
    const char *kw, *expect;
  };
  for (const Bad &c :
       {Bad{"artificial_stress -0.1 1e-3", "artificial_stress eps must be >= 0"},
        Bad{"artificial_stress 0.2 0", "the particle spacing dp must be > 0"},
        Bad{"artificial_stress 0.2", "Illegal pair_style sph/quintic/viscous artificial_stress"},
        Bad{"artificial_stress 0.2 3.5e-3", "is outside the kernel support 3 h = 0.003"}}) {
    auto deck = lattice(4, std::string("sph/quintic/viscous ") + c.kw, 1.0, "");
    deck.push_back("run 0 post no");
    const std::string err = error_of(deck);
    EXPECT_NE(err.find(c.expect), std::string::npos) << c.kw << ": got '" << err << "'";
  }
}

// tensile_control yes (the difference form of the pressure gradient for particles in tension, as
// the TIC of delta+-SPH): a uniform tension exerts no pair force, so the displaced particle is
// neither pulled further nor anywhere else; compression is the symmetric form bitwise
TEST(Rheology, TensileControlRemovesThePullOfAUniformTension)
{
  const auto tens0 = forces_displaced(990.0, "");
  const auto tens = forces_displaced(990.0, "tensile_control yes");
  double scale = 0.0, worst = 0.0;
  for (size_t k = 0; k < tens.size(); k++) {
    scale = std::max(scale, std::fabs(tens0[k]));
    worst = std::max(worst, std::fabs(tens[k]));
  }
  EXPECT_GT(scale, 0.0);
  EXPECT_LT(worst, 1e-12 * scale) << "no pair force from a uniform tension";
  EXPECT_EQ(forces_displaced(1010.0, "tensile_control yes"), forces_displaced(1010.0, ""))
      << "compression: the symmetric form";
  auto deck =
      lattice(4, "sph/quintic/viscous artificial_stress 0.2 1e-3 tensile_control yes", 1.0, "");
  EXPECT_NE(error_of(deck).find("give one"), std::string::npos);
}

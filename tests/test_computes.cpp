// SPDX-License-Identifier: GPL-2.0-only
// compute stress/clm and compute contacts/clm: sums against LAMMPS's own
// pair pressure on a sheared dense packing (1 and 2 ranks, newton on and
// off), and exact values for hand-built three-sphere configurations.

#include "lammps_session.h"

#include "library.h"

#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>
#include <cstdio>
#include <string>

namespace {

const std::string packing = std::string(LUBECLM_SOURCE_DIR) + "/examples/shear/in.packing";
const std::string packing_data = "computes_packing.data";

class PackingEnvironment : public ::testing::Environment {
 public:
  void SetUp() override
  {
    LammpsSession lmp;
    lmp.run("variable N equal 400\nvariable phi equal 0.56\nvariable seed equal 99\n"
            "include " + packing + "\nwrite_data " + packing_data);
  }
};
const auto *packing_environment = ::testing::AddGlobalTestEnvironment(new PackingEnvironment);

enum Row { TOTAL, FLUID, CONTACT, CONTACT_NORMAL, CONTACT_TANGENTIAL, KINETIC };

struct StressResult {
  double rows[6][6];
  double pressure[6];    // compute pressure NULL pair
  double volume;
  std::vector<double> peratom;    // 18 columns per atom
};

// threads > 0: pair_style lubricate/clm/omp on that many OpenMP threads
StressResult sheared_stress(MPI_Comm comm, const std::string &newton, int threads = 0)
{
  LammpsSession lmp(comm);
  if (threads > 0) lmp.run("package omp " + std::to_string(threads));
  lmp.run("newton " + newton +
          "\nunits lj\natom_style sphere\natom_modify map array\ncomm_modify vel yes\n"
          "read_data " + packing_data +
          "\npair_style lubricate/clm" + std::string(threads > 0 ? "/omp" : "") +
          " 1.0\npair_coeff * * 1.0e4 2857.0 1.0 0.5\n"
          "neighbor 0.1 bin\nvelocity all create 0.02 4928459 loop all\n"
          "velocity all ramp vx 0.0 $(0.5*ly) y 0.0 $(ly) sum yes\n"
          "fix integrate all nve/sphere\nfix shear all deform 1 xy erate 0.5 remap v\n"
          "timestep 1e-4\ncompute pp all pressure NULL pair\ncompute sc all stress/clm\n"
          "compute sa all stress/clm/atom\ndump peratom all custom 300 /dev/null c_sa[*]\n"
          "thermo_style custom step c_pp[1] c_sc[1][1]\nthermo 300\nrun 300 post no");
  StressResult out;
  auto **rows = (double **) lammps_extract_compute(lmp.handle(), "sc", LMP_STYLE_GLOBAL, LMP_TYPE_ARRAY);
  auto *p = (double *) lammps_extract_compute(lmp.handle(), "pp", LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR);
  for (int r = 0; r < 6; r++)
    for (int k = 0; k < 6; k++) out.rows[r][k] = rows[r][k];
  for (int k = 0; k < 6; k++) out.pressure[k] = p[k];
  out.volume = lmp.thermo("vol");
  out.peratom.resize(18 * lmp.natoms());
  lammps_gather(lmp.handle(), "c_sa", 1, 18, out.peratom.data());
  return out;
}

double largest(const double *v)
{
  double m = 0.0;
  for (int k = 0; k < 6; k++) m = std::fmax(m, std::fabs(v[k]));
  return m;
}

void check_sums(const StressResult &s, const std::string &what)
{
  const double scale = largest(s.pressure);
  ASSERT_GT(scale, 0.0);
  ASSERT_GT(largest(s.rows[FLUID]), 1e-3 * scale) << what;          // both parts present
  ASSERT_GT(largest(s.rows[CONTACT_TANGENTIAL]), 1e-3 * scale) << what;
  for (int k = 0; k < 6; k++) {
    EXPECT_NEAR(s.rows[TOTAL][k], s.pressure[k], 1e-12 * scale) << what << " component " << k;
    EXPECT_NEAR(s.rows[TOTAL][k], s.rows[FLUID][k] + s.rows[CONTACT][k], 1e-12 * scale) << what;
    EXPECT_NEAR(s.rows[CONTACT][k], s.rows[CONTACT_NORMAL][k] + s.rows[CONTACT_TANGENTIAL][k],
                1e-12 * scale)
        << what;
    EXPECT_EQ(s.rows[KINETIC][k], 0.0);
    // per-atom parts sum to -(part pressure) V, as for compute stress/atom
    for (int part = 0; part < 3; part++) {
      double sum = 0.0;
      for (size_t i = 0; i < s.peratom.size() / 18; i++) sum += s.peratom[18 * i + 6 * part + k];
      const Row row = part == 0 ? FLUID : (part == 1 ? CONTACT_NORMAL : CONTACT_TANGENTIAL);
      EXPECT_NEAR(-sum / s.volume, s.rows[row][k], 1e-10 * scale) << what << " part " << part;
    }
  }
}

bool is_rank0()
{
  int me = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  return me == 0;
}

}    // namespace

TEST(StressCLM, RowsSumToTotalEqualToPairPressure)
{
  for (const char *newton : {"on", "off"}) {
    const StressResult two = sheared_stress(MPI_COMM_WORLD, newton);
    check_sums(two, std::string("2 ranks newton ") + newton);
    if (is_rank0()) {
      const StressResult one = sheared_stress(MPI_COMM_SELF, newton);
      check_sums(one, std::string("1 rank newton ") + newton);
      const double scale = largest(two.pressure);
      for (int r = 0; r < 6; r++)
        for (int k = 0; k < 6; k++)
          EXPECT_NEAR(one.rows[r][k], two.rows[r][k], 1e-10 * scale) << "row " << r << " " << k;
    }
  }
}

// lubricate/clm/omp on 2 threads: the stress rows (every part), the pair virial of compute
// pressure and the per-atom parts equal the serial style's (2 ranks, newton on and off)
TEST(StressCLM, OpenMPRowsPerAtomAndVirialEqualSerial)
{
  if (!has_omp_style())
    GTEST_SKIP() << "LAMMPS built without the OPENMP package: no lubricate/clm/omp";
  for (const char *newton : {"on", "off"}) {
    const StressResult serial = sheared_stress(MPI_COMM_WORLD, newton);
    const StressResult omp = sheared_stress(MPI_COMM_WORLD, newton, 2);
    const std::string what = std::string("omp newton ") + newton;
    check_sums(omp, what);
    const double scale = largest(serial.pressure);
    for (int k = 0; k < 6; k++) {
      EXPECT_NEAR(omp.pressure[k], serial.pressure[k], 1e-10 * scale) << what << " virial " << k;
      for (int r = 0; r < 6; r++)
        EXPECT_NEAR(omp.rows[r][k], serial.rows[r][k], 1e-10 * scale) << what << " row " << r << " " << k;
    }
    ASSERT_EQ(omp.peratom.size(), serial.peratom.size());
    EXPECT_LT(max_relative_difference(omp.peratom, serial.peratom), 1e-10) << what;
    // and the per-atom parts are not all zero
    double atom_scale = 0.0;
    for (double x : serial.peratom) atom_scale = std::fmax(atom_scale, std::fabs(x));
    EXPECT_GT(atom_scale, 0.0);
  }
}

TEST(StressCLM, KineticPartEqualsComputePressureKinetic)
{
  // with ke T: row 6 is the kinetic part of compute pressure T, and row 1
  // equals compute pressure T (kinetic + pair)
  LammpsSession lmp;
  lmp.run("units lj\natom_style sphere\natom_modify map array\ncomm_modify vel yes\n"
          "read_data " + packing_data +
          "\npair_style lubricate/clm 1.0\npair_coeff * * 1.0e4 2857.0 1.0 0.5\n"
          "neighbor 0.1 bin\nvelocity all create 50.0 4928459 loop all\n"
          "fix integrate all nve/sphere\ntimestep 1e-4\ncompute t all temp\n"
          "compute pt all pressure t\ncompute pp all pressure NULL pair\n"
          "compute sc all stress/clm ke t\n"
          "thermo_style custom step c_pt[1] c_pp[1] c_sc[1][1]\nthermo 50\nrun 50 post no");
  auto **rows = (double **) lammps_extract_compute(lmp.handle(), "sc", LMP_STYLE_GLOBAL, LMP_TYPE_ARRAY);
  auto *pt = (double *) lammps_extract_compute(lmp.handle(), "pt", LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR);
  auto *pp = (double *) lammps_extract_compute(lmp.handle(), "pp", LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR);
  const double scale = largest(pt);
  ASSERT_GT(std::fabs(pt[0] - pp[0]), 1e-3 * scale);    // a real kinetic part
  for (int k = 0; k < 6; k++) {
    EXPECT_NEAR(rows[KINETIC][k], pt[k] - pp[k], 1e-12 * scale) << k;
    EXPECT_NEAR(rows[TOTAL][k], pt[k], 1e-12 * scale) << k;
  }
  // the kinetic tensor m v v is symmetric: its antisymmetric columns 7-9 are 0
  for (int k = 6; k < 9; k++) EXPECT_EQ(rows[KINETIC][k], 0.0) << k;
}

// ------------------------------------------------------------ hand-built

namespace {

// Sphere 1 (d = 1) at the origin touches sphere 2 along +x with overlap 2e-3
// (kn delta = 2 > F_CL = 1: frictional) and sphere 3 at 120 degrees in the xy
// plane with overlap 5e-4 (0.5 < F_CL: frictionless); 2 and 3 do not touch.
// eta_f = 0, at rest.
const double kn = 1000.0, d1 = 2e-3, d3 = 5e-4;
const double c60 = -0.5, s60 = std::sqrt(3.0) / 2.0;    // cos and sin of 120 degrees

std::string three_spheres(double lbox, const std::string &newton = "on",
                          const std::string &group = "all")
{
  auto num = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%.17g", v);
    return std::string(buf);
  };
  const double L = lbox / 2;
  return "newton " + newton + "\nunits lj\natom_style sphere\natom_modify map array\nregion box block " + num(-L) + " " +
      num(L) + " " + num(-L) + " " + num(L) + " " + num(-L) + " " + num(L) +
      "\ncreate_box 1 box\ncreate_atoms 1 single 0 0 0\ncreate_atoms 1 single " + num(1 - d1) +
      " 0 0\ncreate_atoms 1 single " + num((1 - d3) * c60) + " " + num((1 - d3) * s60) +
      " 0\nset group all diameter 1.0\nset group all density 1.0\ncomm_modify vel yes\n"
      "neighbor 0.3 bin\npair_style lubricate/clm 0.0\npair_coeff * * 1000 500 1.0 1.0\n"
      "group sub id 1 2\ncompute cc " + group + " contacts/clm\ncompute sc all stress/clm\n"
      "thermo_style custom step c_cc[1] c_sc[1][1]\nrun 0 post no";
}

}    // namespace

TEST(ContactsCLM, ThreeSpheresExactCountsFabricAndOverlaps)
{
  for (const char *newton : {"on", "off"}) {
  SCOPED_TRACE(std::string("newton ") + newton);
  LammpsSession lmp;
  lmp.run(three_spheres(10.0, newton));
  auto *v = (double *) lammps_extract_compute(lmp.handle(), "cc", LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR);
  ASSERT_NE(v, nullptr);
  EXPECT_NEAR(v[0], 2.0 / 3.0, 1e-15);    // Z frictionless: 1 contact x 2 ends / 3 spheres
  EXPECT_NEAR(v[1], 2.0 / 3.0, 1e-15);    // Z frictional
  EXPECT_NEAR(v[2], 0.5, 1e-15);          // f
  EXPECT_NEAR(v[3], 0.5 * (d1 + d3) / 0.5, 1e-12);    // mean overlap / d_ij (d_ij = 0.5)
  EXPECT_NEAR(v[4], d1 / 0.5, 1e-12);
  // frictionless fabric: n = (-1/2, sqrt3/2, 0) up to sign
  const double fl[6] = {0.25 - 1.0 / 3, 0.75 - 1.0 / 3, -1.0 / 3, c60 * s60, 0, 0};
  // frictional fabric: n = x
  const double fr[6] = {2.0 / 3, -1.0 / 3, -1.0 / 3, 0, 0, 0};
  for (int k = 0; k < 6; k++) {
    EXPECT_NEAR(v[5 + k], fl[k], 1e-12) << k;
    EXPECT_NEAR(v[11 + k], fr[k], 1e-12) << k;
    EXPECT_NEAR(v[17 + k], 0.5 * (fl[k] + fr[k]), 1e-12) << k;
  }
  }
}

// A sub-group {1, 2}: only the frictional contact 1-2 has both atoms in it, N = 2
TEST(ContactsCLM, SubGroupCountsOnlyItsContacts)
{
  for (const char *newton : {"on", "off"}) {
    SCOPED_TRACE(std::string("newton ") + newton);
    LammpsSession lmp;
    lmp.run(three_spheres(10.0, newton, "sub"));
    auto *v = (double *) lammps_extract_compute(lmp.handle(), "cc", LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR);
    ASSERT_NE(v, nullptr);
    EXPECT_EQ(v[0], 0.0);                   // no frictionless contact inside the group
    EXPECT_NEAR(v[1], 1.0, 1e-15);          // Z frictional: 1 contact x 2 ends / 2 atoms
    EXPECT_NEAR(v[2], 1.0, 1e-15);          // f
    EXPECT_NEAR(v[3], d1 / 0.5, 1e-12);     // mean overlap / d_ij
    EXPECT_NEAR(v[4], d1 / 0.5, 1e-12);
    const double fr[6] = {2.0 / 3, -1.0 / 3, -1.0 / 3, 0, 0, 0};
    for (int k = 0; k < 6; k++) {
      EXPECT_EQ(v[5 + k], 0.0) << k;        // an empty class gives zeros
      EXPECT_NEAR(v[11 + k], fr[k], 1e-12) << k;
      EXPECT_NEAR(v[17 + k], fr[k], 1e-12) << k;
    }
  }
}

// The same three spheres in 2d: the contact normals lie in the xy plane, so the fabric is
// nn - I/2 there and A_zz = 0 (not the 3d -1/3)
TEST(ContactsCLM, FabricIn2dIsTracelessInThePlane)
{
  std::string input = three_spheres(10.0);
  const std::string box = "region box block -5 5 -5 5 -5 5";
  ASSERT_NE(input.find(box), std::string::npos);
  input.replace(input.find(box), box.size(), "dimension 2\nregion box block -5 5 -5 5 -0.5 0.5");
  LammpsSession lmp;
  lmp.run(input);
  auto *v = (double *) lammps_extract_compute(lmp.handle(), "cc", LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR);
  ASSERT_NE(v, nullptr);
  EXPECT_NEAR(v[0], 2.0 / 3.0, 1e-15);
  EXPECT_NEAR(v[1], 2.0 / 3.0, 1e-15);
  const double fl[6] = {0.25 - 0.5, 0.75 - 0.5, 0.0, c60 * s60, 0, 0};
  const double fr[6] = {0.5, -0.5, 0.0, 0, 0, 0};
  for (int k = 0; k < 6; k++) {
    EXPECT_NEAR(v[5 + k], fl[k], 1e-12) << k;
    EXPECT_NEAR(v[11 + k], fr[k], 1e-12) << k;
    EXPECT_NEAR(v[17 + k], 0.5 * (fl[k] + fr[k]), 1e-12) << k;
  }
}

// stress/clm/atom on a sub-group: the atoms outside it get zeros, the one inside its own
// half of the contact virial (the same as on group all)
TEST(StressCLM, PerAtomZerosOutsideItsGroup)
{
  std::string input = three_spheres(10.0);
  input.replace(input.find("thermo_style"), 0,
                "compute pa sub stress/clm/atom\ncompute pall all stress/clm/atom\n");
  LammpsSession lmp;
  lmp.run(input);
  const std::vector<double> sub = lmp.gather_output("c_pa", 18), all = lmp.gather_output("c_pall", 18);
  for (int k = 0; k < 18; k++) {
    EXPECT_EQ(sub[2 * 18 + k], 0.0) << "atom 3, column " << k + 1;    // not in {1, 2}
    EXPECT_EQ(sub[k], all[k]) << "atom 1, column " << k + 1;
    EXPECT_EQ(sub[18 + k], all[18 + k]) << "atom 2, column " << k + 1;
  }
  EXPECT_NE(all[2 * 18 + 6], 0.0);    // atom 3 has a contact virial on group all
}

// eta_r = sigma_xy / (eta_f gdot) with the viscosity fix adapt set, not the pair_style's
TEST(StressCLM, RelativeViscosityUsesTheAdaptedViscosity)
{
  LammpsSession lmp;
  lmp.run("units lj\natom_style sphere\natom_modify map array\ncomm_modify vel yes\n"
          "region box block 0 6 0 6 0 6\ncreate_box 1 box\ncreate_atoms 1 single 2 3 3\n"
          "create_atoms 1 single 2.7 2.3 3\nset group all diameter 1.0\nset group all density 1.0\n"
          "neighbor 0.3 bin\npair_style lubricate/clm 1.0\npair_coeff * * 1e4 0.0 0.0 0.0\n"
          "fix integrate all nve/sphere\nvariable e equal 2.5\n"
          "fix thick all adapt 1 pair lubricate/clm eta * * v_e\n"
          "compute s all stress/clm rate 0.2\nthermo_style custom step c_s[2] c_s[3]\n"
          "run 1 post no");
  auto *v = (double *) lammps_extract_compute(lmp.handle(), "s", LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR);
  ASSERT_NE(v, nullptr);
  ASSERT_GT(std::fabs(v[1]), 1e-6);
  EXPECT_NEAR(v[2], v[1] / (2.5 * 0.2), 1e-12 * std::fabs(v[2]));
}

// under pair_style hybrid/overlay stress/clm reports the lubricate/clm sub-style alone: its
// total row is stock compute pressure NULL pair/hybrid lubricate/clm, not the whole pair's
TEST(StressCLM, UnderHybridOnlyItsSubStyle)
{
  std::string input = three_spheres(10.0);
  const std::string style = "pair_style lubricate/clm 0.0\npair_coeff * * 1000 500 1.0 1.0\n";
  ASSERT_NE(input.find(style), std::string::npos);
  input.replace(input.find(style), style.size(),
                "pair_style hybrid/overlay lubricate/clm 0.0 soft 1.0\n"
                "pair_coeff * * lubricate/clm 1000 500 1.0 1.0\npair_coeff * * soft 50.0\n"
                "compute ph all pressure NULL pair/hybrid lubricate/clm\n"
                "compute pall all pressure NULL pair\n");
  input.replace(input.find("thermo_style custom step"), 24, "thermo_style custom step c_ph[1] c_pall[1]");
  LammpsSession lmp;
  lmp.run(input);
  auto **rows = (double **) lammps_extract_compute(lmp.handle(), "sc", LMP_STYLE_GLOBAL, LMP_TYPE_ARRAY);
  auto *ph = (double *) lammps_extract_compute(lmp.handle(), "ph", LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR);
  auto *pall = (double *) lammps_extract_compute(lmp.handle(), "pall", LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR);
  ASSERT_NE(rows, nullptr);
  ASSERT_GT(std::fabs(pall[0] - ph[0]), 1e-3 * std::fabs(ph[0])) << "soft must add a virial";
  for (int k = 0; k < 6; k++) EXPECT_NEAR(rows[TOTAL][k], ph[k], 1e-12 * std::fabs(ph[0])) << k;
}

TEST(StressCLM, ThreeSpheresExactContactStress)
{
  const double lbox = 10.0;
  LammpsSession lmp;
  lmp.run(three_spheres(lbox));
  auto **rows = (double **) lammps_extract_compute(lmp.handle(), "sc", LMP_STYLE_GLOBAL, LMP_TYPE_ARRAY);
  ASSERT_NE(rows, nullptr);
  // W = sum over contacts of r F_n n n, with r = 1 - delta and F_n = kn delta
  const double w1 = (1 - d1) * kn * d1, w3 = (1 - d3) * kn * d3;
  const double V = lbox * lbox * lbox;
  const double expect[6] = {(w1 + w3 * c60 * c60) / V, w3 * s60 * s60 / V, 0.0, w3 * c60 * s60 / V, 0, 0};
  for (int k = 0; k < 6; k++) {
    EXPECT_NEAR(rows[CONTACT_NORMAL][k], expect[k], 1e-15) << k;
    EXPECT_NEAR(rows[TOTAL][k], expect[k], 1e-15) << k;
    EXPECT_EQ(rows[FLUID][k], 0.0);
    EXPECT_EQ(rows[CONTACT_TANGENTIAL][k], 0.0);
  }
  auto *vec = (double *) lammps_extract_compute(lmp.handle(), "sc", LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR);
  EXPECT_NEAR(vec[0], (expect[0] + expect[1]) / 3.0, 1e-15);    // P
  EXPECT_NEAR(vec[1], -expect[3], 1e-15);                       // sigma_xy = -P_xy
  EXPECT_EQ(vec[2], 0.0);                                       // no rate, no fluid: eta_r 0
}

TEST(StressCLM, ErrorsNameTheProblem)
{
  {
  LammpsSession lmp;
  lmp.run("units lj\natom_style sphere\nregion box block 0 4 0 4 0 4\ncreate_box 1 box\n"
          "create_atoms 1 single 1 1 1\ncomm_modify vel yes\npair_style lubricate/clm 1.0\n"
          "pair_coeff * * 1000 500 1 1");
  EXPECT_NE(lmp.error_of("compute a all stress/clm rate -1").find("rate = -1 must be > 0"),
            std::string::npos);
  EXPECT_NE(lmp.error_of("compute b all stress/clm speed 1").find("Unknown compute stress/clm keyword: speed"),
            std::string::npos);
  EXPECT_NE(lmp.error_of("compute c all stress/clm ke").find("keyword ke needs a value"),
            std::string::npos);
  EXPECT_NE(lmp.error_of("compute d all contacts/clm 1").find("takes no arguments"), std::string::npos);
  EXPECT_NE(lmp.error_of("compute e all stress/clm/atom rate 1").find("takes no keywords"),
            std::string::npos);
  }
  LammpsSession other;
  other.run("units lj\natom_style sphere\nregion box block 0 4 0 4 0 4\ncreate_box 1 box\n"
            "create_atoms 1 single 1 1 1\npair_style zero 1.0\npair_coeff * *\n"
            "compute s all stress/clm\nthermo_style custom step c_s[1]");
  EXPECT_NE(other.error_of("run 0").find("requires pair_style lubricate/clm"), std::string::npos);
}

// linear.mat (output/mat_file) read back with libmatio's reader: the top-level A, B, C, D are
// the primary model's, bit for bit, the names are there as char cells, and every
// equilibrium is in `models`.
#include "sailcone/output/mat_file.hpp"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <matio.h>

#include "sailcone/config/simulation_config.hpp"

namespace sailcone::output {
namespace {

TEST(MatFile, TheModelsReadBackBitForBit) {
  const config::SimulationSpec spec =
      config::load_simulation_file(std::string(SAILCONE_SOURCE_DIR) + "/analysis/fig7-potential-control.json");
  const LinearAnalysis a = linearize(spec);
  ASSERT_TRUE(a.primary);
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "sailcone_mat_file_test";
  std::filesystem::create_directories(dir);
  const std::filesystem::path f = dir / "linear.mat";
  write_linear_mat(f, a);
  mat_t* mat = Mat_Open(f.c_str(), MAT_ACC_RDONLY);
  ASSERT_NE(mat, nullptr);
  const linear::StateSpace& s = a.equilibria[*a.primary].model;
  for (const auto& [name, m] : {std::pair<const char*, const Eigen::MatrixXd*>{"A", &s.A},
                                {"B", &s.B},
                                {"C", &s.C},
                                {"D", &s.D},
                                {"K", &s.K},
                                {"A_open", &s.A_open}}) {
    matvar_t* v = Mat_VarRead(mat, name);
    ASSERT_NE(v, nullptr) << name;
    ASSERT_EQ(v->rank, 2);
    ASSERT_EQ(v->dims[0], static_cast<size_t>(m->rows())) << name;
    ASSERT_EQ(v->dims[1], static_cast<size_t>(m->cols())) << name;
    const auto* d = static_cast<const double*>(v->data);
    for (Eigen::Index c = 0; c < m->cols(); ++c) {
      for (Eigen::Index r = 0; r < m->rows(); ++r) EXPECT_EQ(d[c * m->rows() + r], (*m)(r, c)) << name;
    }
    Mat_VarFree(v);
  }
  matvar_t* names = Mat_VarRead(mat, "state_names");
  ASSERT_NE(names, nullptr);
  EXPECT_EQ(names->class_type, MAT_C_CELL);
  matvar_t* first = Mat_VarGetCell(names, 0);
  ASSERT_NE(first, nullptr);
  EXPECT_EQ(std::string(static_cast<const char*>(first->data), first->dims[1]), "theta_1");
  Mat_VarFree(names);
  matvar_t* models = Mat_VarRead(mat, "models");
  ASSERT_NE(models, nullptr);
  EXPECT_EQ(models->dims[1], a.equilibria.size());
  Mat_VarFree(models);
  Mat_Close(mat);
  // No temporary left beside it.
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) files += e.is_regular_file() ? 1 : 0;
  EXPECT_EQ(files, 1);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace sailcone::output

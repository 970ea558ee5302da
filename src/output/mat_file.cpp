#include "sailcone/output/mat_file.hpp"

#include <cerrno>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <matio.h>

#include "sailcone/internal/atomic_file.hpp"
#include "sailcone/output/io_error.hpp"

namespace sailcone::output {

namespace {

struct VarFree {
  void operator()(matvar_t* v) const { Mat_VarFree(v); }
};
using Var = std::unique_ptr<matvar_t, VarFree>;

/// A variable, or io_error: matio returns NULL when it cannot allocate.
matvar_t* checked(matvar_t* v, const char* name) {
  if (v == nullptr) throw io_error(fmt::format("cannot create the MAT-file variable '{}'", name));
  return v;
}

matvar_t* matrix(const char* name, const Eigen::MatrixXd& m) {
  Eigen::MatrixXd copy = m;  // column-major, as MAT-files store them
  size_t dims[2] = {static_cast<size_t>(m.rows()), static_cast<size_t>(m.cols())};
  return checked(Mat_VarCreate(name, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, copy.data(), 0), name);
}

matvar_t* scalar(const char* name, double x) {
  size_t dims[2] = {1, 1};
  return checked(Mat_VarCreate(name, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, &x, 0), name);
}

matvar_t* text(const char* name, const std::string& s) {
  std::string copy = s;
  size_t dims[2] = {1, s.size()};
  return checked(Mat_VarCreate(name, MAT_C_CHAR, MAT_T_UINT8, 2, dims, copy.data(), 0), name);
}

matvar_t* complex_column(const char* name, const std::vector<std::complex<double>>& z) {
  std::vector<double> re;
  std::vector<double> im;
  for (const auto& x : z) {
    re.push_back(x.real());
    im.push_back(x.imag());
  }
  mat_complex_split_t split{re.data(), im.data()};
  size_t dims[2] = {z.size(), 1};
  return checked(Mat_VarCreate(name, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, &split, MAT_F_COMPLEX), name);
}

matvar_t* names(const char* name, const std::vector<linear::Signal>& s, bool units) {
  size_t dims[2] = {1, s.size()};
  matvar_t* cell = checked(Mat_VarCreate(name, MAT_C_CELL, MAT_T_CELL, 2, dims, nullptr, 0), name);
  for (std::size_t i = 0; i < s.size(); ++i) {
    Mat_VarSetCell(cell, static_cast<int>(i), text(nullptr, units ? s[i].unit : s[i].name));
  }
  return cell;
}

/// The fields of one model, each made by `make(field name)`.
const std::vector<const char*> model_fields{"id", "A",           "B",           "C",           "D",           "A_open",
                                            "K",  "state_names", "state_units", "input_names", "output_names"};

matvar_t* model_field(const char* field, const std::string& id, const linear::StateSpace& s, const char* name) {
  const std::string f = field;
  if (f == "id") return text(name, id);
  if (f == "A") return matrix(name, s.A);
  if (f == "B") return matrix(name, s.B);
  if (f == "C") return matrix(name, s.C);
  if (f == "D") return matrix(name, s.D);
  if (f == "A_open") return matrix(name, s.A_open);
  if (f == "K") return matrix(name, s.K);
  if (f == "state_names") return names(name, s.states, false);
  if (f == "state_units") return names(name, s.states, true);
  if (f == "input_names") return names(name, s.inputs, false);
  return names(name, s.outputs, false);
}

std::string full_id(const LinearEquilibrium& e) {
  return e.branch.empty() ? e.id : e.id + " (" + e.branch + ")";
}

void write(mat_t* mat, matvar_t* v, const std::filesystem::path& target) {
  const Var owner(v);
  if (Mat_VarWrite(mat, v, MAT_COMPRESSION_NONE) != 0) {
    throw io_error(fmt::format("error writing '{}': {}", target.string(), std::strerror(errno)));
  }
}

}  // namespace

void write_linear_mat(const std::filesystem::path& target, const LinearAnalysis& a) {
  AtomicFile file(target);
  struct MatClose {
    void operator()(mat_t* m) const { Mat_Close(m); }
  };
  std::unique_ptr<mat_t, MatClose> mat(Mat_CreateVer(file.temp_path().c_str(), "sailcone linearize", MAT_FT_MAT5));
  if (!mat) throw io_error(fmt::format("cannot create '{}': {}", target.string(), std::strerror(errno)));
  if (a.primary) {
    const LinearEquilibrium& e = a.equilibria[*a.primary];
    for (const char* f : model_fields) write(mat.get(), model_field(f, full_id(e), e.model, f), target);
  }
  write(mat.get(), scalar("omega_o", a.orbit_rate), target);
  {
    std::vector<const char*> fields = model_fields;
    fields.push_back("stable");
    fields.push_back(nullptr);
    size_t dims[2] = {1, a.equilibria.size()};
    matvar_t* s = checked(Mat_VarCreateStruct2("models", 2, dims, fields.data()), "models");
    for (std::size_t i = 0; i < a.equilibria.size(); ++i) {
      const LinearEquilibrium& e = a.equilibria[i];
      for (const char* f : model_fields)
        Mat_VarSetStructFieldByName(s, f, i, model_field(f, full_id(e), e.model, nullptr));
      Mat_VarSetStructFieldByName(s, "stable", i,
                                  scalar(nullptr, e.verdict == equilibria::Verdict::stable ? 1.0 : 0.0));
    }
    write(mat.get(), s, target);
  }
  {
    const char* fields[] = {"monodromy", "multipliers", "period", "stable", nullptr};
    size_t dims[2] = {1, a.responses.size()};
    matvar_t* s = checked(Mat_VarCreateStruct2("responses", 2, dims, fields), "responses");
    for (std::size_t i = 0; i < a.responses.size(); ++i) {
      const LinearResponse& r = a.responses[i];
      Mat_VarSetStructFieldByName(s, "monodromy", i, matrix(nullptr, r.orbit.monodromy));
      Mat_VarSetStructFieldByName(s, "multipliers", i, complex_column(nullptr, r.orbit.multipliers));
      Mat_VarSetStructFieldByName(s, "period", i, scalar(nullptr, r.orbit.period));
      Mat_VarSetStructFieldByName(s, "stable", i,
                                  scalar(nullptr, r.orbit.verdict == equilibria::Verdict::stable ? 1.0 : 0.0));
    }
    write(mat.get(), s, target);
  }
  if (Mat_Close(mat.release()) != 0) throw io_error(fmt::format("error closing '{}'", target.string()));
  file.commit();
}

}  // namespace sailcone::output

#pragma once
// A sweep's matrix: circuits x fleet sizes x seeds x wind speeds x policies over one base
// mission, and the cells it expands to. Pure code over small structs.

#include <cstdint>
#include <string>
#include <vector>

#include "convoy/behaviours/params.h"
#include "convoy/common/point2.h"

namespace convoy::sweep {

struct Circuit {
  std::string name;
  std::vector<Point2> points;  ///< empty: the base mission's own circuit
};

struct Matrix {
  std::string name;
  std::string mission_path;  ///< the base mission file
  std::vector<Circuit> circuits;
  std::vector<int> agents;
  std::uint64_t seed_first = 1;
  int seed_count = 1;
  std::vector<double> wind_mps = {0.0};
  std::vector<behaviours::Policy> policies;
  /// Throws convoy::ConfigError naming the field and the value (circuit names unique and
  /// [A-Za-z0-9_-], none or >= 2 points, agents in [2, 200], seed_count >= 1, wind in [0, 30]).
  void validate() const;
};

/// One run of a sweep.
struct Cell {
  std::size_t circuit = 0;  ///< index into Matrix::circuits
  int agents = 0;
  std::uint64_t seed = 0;
  double wind_mps = 0.0;
  behaviours::Policy policy = behaviours::Policy::kPdPsc;
};

/// Every cell, circuit-major then agents, seed, wind and policy (the order results are
/// reported in, whatever order they ran in).
std::vector<Cell> expand(const Matrix& m);

/// "stress/n6/s3/w0/pd_psc": names a cell in tables and progress output.
std::string cell_label(const Matrix& m, const Cell& c);

/// The convoy_bench command that re-runs the cell alone (with --out DIR for its plots).
std::string rerun_command(const Matrix& m, const Cell& c);

}  // namespace convoy::sweep

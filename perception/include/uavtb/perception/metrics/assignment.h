// Optimal linear assignment on a rectangular cost matrix with forbidden pairs
// (private to the tracking metrics).
#pragma once

#include <limits>
#include <vector>

namespace uavtb::perception::detail {

// A cost that forbids its pair. Any non-finite entry (inf or NaN) forbids too,
// as np.nan does in py-motmetrics' distance matrices.
inline constexpr double kForbidden = std::numeric_limits<double>::infinity();

// Dense row-major rows x cols matrix of pair costs, every entry kForbidden
// until set.
class CostMatrix {
 public:
  CostMatrix(int rows, int cols);
  int rows() const { return rows_; }
  int cols() const { return cols_; }
  double& operator()(int r, int c) { return cost_[Index(r, c)]; }
  double operator()(int r, int c) const { return cost_[Index(r, c)]; }

 private:
  int Index(int r, int c) const { return r * cols_ + c; }
  int rows_, cols_;
  std::vector<double> cost_;
};

struct Assignment {
  std::vector<int> col_of_row;  // -1: the row is unassigned
  std::vector<int> row_of_col;  // -1: the column is unassigned
  int size = 0;                 // assigned pairs
  double cost = 0;              // sum of the assigned pairs' costs
};

// Kuhn-Munkres (Hungarian) algorithm with row and column potentials and
// shortest augmenting paths, O(min(R, C)^2 * max(R, C)) for R rows, C columns.
//
// Returns a matching of largest size among the allowed (finite) pairs and,
// among those, one of least total cost: the solver assigns every row of the
// shorter side, comparing costs lexicographically as (forbidden pairs used,
// sum of finite costs), then drops the forbidden pairs. This is what
// py-motmetrics gets by replacing forbidden entries with a cost larger than
// any assignment of finite ones (lap.py, add_expensive_edges), without a big
// number that would cost the finite sum its precision. Costs may be negative.
//
// Deterministic: the result depends on the matrix alone. Ties between equally
// good matchings are broken by the scan order: rows of the shorter side are
// added first to last, and each augmenting step takes the lowest-numbered
// column among equal reduced costs.
Assignment SolveAssignment(const CostMatrix& costs);

}  // namespace uavtb::perception::detail

#include "uavtb/perception/metrics/assignment.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace uavtb::perception::detail {
namespace {

// A cost ordered lexicographically: forbidden pairs first, then the finite
// sum. Potentials and reduced costs live in the same group (Z x R with
// lexicographic order), where the Hungarian algorithm's proofs hold unchanged.
struct LexCost {
  std::int64_t forbidden = 0;
  double sum = 0;
};
LexCost operator+(LexCost a, LexCost b) { return {a.forbidden + b.forbidden, a.sum + b.sum}; }
LexCost operator-(LexCost a, LexCost b) { return {a.forbidden - b.forbidden, a.sum - b.sum}; }
bool operator<(LexCost a, LexCost b) {
  return a.forbidden != b.forbidden ? a.forbidden < b.forbidden : a.sum < b.sum;
}
// Larger than any reduced cost: those stay within +-(rows + 1) forbidden pairs.
constexpr LexCost kUnreached{std::numeric_limits<std::int64_t>::max() / 4, 0};

LexCost Entry(double c) { return std::isfinite(c) ? LexCost{0, c} : LexCost{1, 0}; }

// e[i][j], n <= m, solved with the shortest-augmenting-path form of the
// Hungarian algorithm (1-based internally; column 0 is the virtual start).
// Returns the column of each row.
template <class EntryFn>
std::vector<int> SolveRowsLeqCols(int n, int m, EntryFn entry) {
  std::vector<LexCost> u(n + 1), v(m + 1), min_reduced(m + 1);
  std::vector<int> row_of(m + 1, 0), way(m + 1, 0);
  std::vector<char> visited(m + 1);
  for (int i = 1; i <= n; ++i) {
    row_of[0] = i;
    int j0 = 0;
    std::fill(min_reduced.begin(), min_reduced.end(), kUnreached);
    std::fill(visited.begin(), visited.end(), 0);
    do {
      visited[j0] = 1;
      const int i0 = row_of[j0];
      LexCost delta = kUnreached;
      int j1 = 0;
      for (int j = 1; j <= m; ++j) {
        if (visited[j]) continue;
        const LexCost reduced = entry(i0 - 1, j - 1) - u[i0] - v[j];
        if (reduced < min_reduced[j]) {
          min_reduced[j] = reduced;
          way[j] = j0;
        }
        if (min_reduced[j] < delta) {
          delta = min_reduced[j];
          j1 = j;
        }
      }
      for (int j = 0; j <= m; ++j) {
        if (visited[j]) {
          u[row_of[j]] = u[row_of[j]] + delta;
          v[j] = v[j] - delta;
        } else {
          min_reduced[j] = min_reduced[j] - delta;
        }
      }
      j0 = j1;
    } while (row_of[j0] != 0);
    do {
      const int j1 = way[j0];
      row_of[j0] = row_of[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  std::vector<int> col_of(n, -1);
  for (int j = 1; j <= m; ++j) {
    if (row_of[j] != 0) col_of[row_of[j] - 1] = j - 1;
  }
  return col_of;
}

}  // namespace

CostMatrix::CostMatrix(int rows, int cols)
    : rows_(rows), cols_(cols), cost_(static_cast<size_t>(rows) * cols, kForbidden) {}

Assignment SolveAssignment(const CostMatrix& costs) {
  const int rows = costs.rows(), cols = costs.cols();
  Assignment out;
  out.col_of_row.assign(rows, -1);
  out.row_of_col.assign(cols, -1);
  if (rows == 0 || cols == 0) return out;
  // The solver assigns every row of the shorter side; run it on the transpose
  // when there are more rows than columns.
  const bool transposed = rows > cols;
  const std::vector<int> partner =
      transposed ? SolveRowsLeqCols(cols, rows, [&](int i, int j) { return Entry(costs(j, i)); })
                 : SolveRowsLeqCols(rows, cols, [&](int i, int j) { return Entry(costs(i, j)); });
  for (int k = 0; k < static_cast<int>(partner.size()); ++k) {
    const int r = transposed ? partner[k] : k;
    const int c = transposed ? k : partner[k];
    if (!std::isfinite(costs(r, c))) continue;
    out.col_of_row[r] = c;
    out.row_of_col[c] = r;
    ++out.size;
  }
  // Summed in row order so the total does not depend on the orientation.
  for (int r = 0; r < rows; ++r) {
    if (out.col_of_row[r] >= 0) out.cost += costs(r, out.col_of_row[r]);
  }
  return out;
}

}  // namespace uavtb::perception::detail

// The DM642 Zernike tables (dm642/zernike.h), built on the host from the
// float basis (moments/zernike.h, grid_size 64): V*_nl at the cell centres
// of one quadrant, rounded to Q15. On the board these are a constant image
// computed offline; this file is not part of the float-free kernel objects.
#include <algorithm>
#include <cmath>

#include "uavtb/perception/dm642/zernike.h"
#include "uavtb/perception/moments/zernike.h"

namespace {

int16_t ToQ15(double v) {
  return static_cast<int16_t>(std::clamp<long>(std::lround(v * 32768.0), -32768, 32767));
}

}  // namespace

extern "C" int32_t dm642_zernike_build_tables(dm642_zernike_tables* tables) {
  namespace perception = uavtb::perception;
  perception::ZernikeOptions options;
  options.max_order = DM642_ZERNIKE_MAX_ORDER;
  options.radius_scale = 2.5;
  options.grid_size = DM642_ZERNIKE_GRID;
  const auto basis = perception::ZernikeBasis::Create(options);
  if (!basis.ok() || basis->indices().size() != DM642_ZERNIKE_MOMENTS) return -1;
  for (int j = 0; j < DM642_ZERNIKE_MOMENTS; ++j) {
    tables->n[j] = static_cast<int16_t>(basis->indices()[j].n);
    tables->l[j] = static_cast<int16_t>(basis->indices()[j].l);
  }
  // Quadrant u > 0, v > 0: rows 0..31 (v up), columns 32..63; the same
  // inside-the-disk rule as the float grid (cell centre at rho <= 1).
  constexpr int kGrid = DM642_ZERNIKE_GRID;
  int cells = 0;
  for (int row = 0; row < kGrid / 2; ++row) {
    for (int col = kGrid / 2; col < kGrid; ++col) {
      const double u = (col + 0.5) * 2.0 / kGrid - 1, v = 1 - (row + 0.5) * 2.0 / kGrid;
      if (u * u + v * v > 1) continue;
      if (cells >= DM642_ZERNIKE_QUADRANT_CELLS) return -1;
      tables->cell_row[cells] = static_cast<uint8_t>(row);
      tables->cell_col[cells] = static_cast<uint8_t>(col);
      for (int j = 0; j < DM642_ZERNIKE_MOMENTS; ++j) {
        const std::complex<double> value = basis->GridValue(j, row, col);
        tables->re[j][cells] = ToQ15(value.real());
        tables->im[j][cells] = ToQ15(value.imag());
      }
      ++cells;
    }
  }
  tables->cells = cells;
  return cells == DM642_ZERNIKE_QUADRANT_CELLS ? 0 : -1;
}

// Binary pose-table file (layout in pose_table.h). Values are copied byte for
// byte, so the file is little-endian on the little-endian targets the
// static_assert admits, and doubles round-trip exactly.
#include <bit>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <string_view>

#include "uavtb/core/atomic_file.h"
#include "uavtb/perception/pose/pose_table.h"

namespace uavtb::perception {
namespace {

static_assert(std::endian::native == std::endian::little, "pose table files are little-endian");

constexpr std::string_view kMagic = "UAVTBPLT";
constexpr int32_t kVersion = 1;
// Per entry: index (int32), pitch, yaw, roll, theta, m00 (doubles).
constexpr size_t kEntryHeaderBytes = sizeof(int32_t) + 5 * sizeof(double);

template <class T>
void Put(std::string& out, T value) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  out.append(bytes, sizeof(T));
}

// Reads fixed-size values from the file's bytes; after the first overrun
// every read fails.
class Reader {
 public:
  explicit Reader(std::string_view bytes) : bytes_(bytes) {}
  template <class T>
  bool Get(T& value) {
    if (bytes_.size() - pos_ < sizeof(T)) return false;
    std::memcpy(&value, bytes_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return true;
  }
  size_t remaining() const { return bytes_.size() - pos_; }

 private:
  std::string_view bytes_;
  size_t pos_ = 0;
};

Status FileError(const std::filesystem::path& path, const std::string& what) {
  return Status::Error(path.string() + ": " + what);
}

// The options block: kind, complex radial order, Zernike order, radius
// scale, grid size, Hu scaling, reference range.
void PutOptions(std::string& out, const PoseTableOptions& o) {
  Put<int32_t>(out, static_cast<int32_t>(o.signature.kind));
  Put<int32_t>(out, o.signature.vector.complex_radial.max_order);
  Put<int32_t>(out, o.signature.vector.zernike.max_order);
  Put<double>(out, o.signature.vector.zernike.radius_scale);
  Put<int32_t>(out, o.signature.vector.zernike.grid_size);
  Put<int32_t>(out, static_cast<int32_t>(o.signature.hu_scaling));
  Put<double>(out, o.reference_range_m);
}

bool GetOptions(Reader& in, PoseTableOptions& o) {
  int32_t kind = 0, crm_order = 0, zernike_order = 0, grid = 0, hu = 0;
  double radius_scale = 0, range = 0;
  if (!(in.Get(kind) && in.Get(crm_order) && in.Get(zernike_order) && in.Get(radius_scale) &&
        in.Get(grid) && in.Get(hu) && in.Get(range))) {
    return false;
  }
  o.signature.kind = static_cast<MomentKind>(kind);
  o.signature.vector.complex_radial.max_order = crm_order;
  o.signature.vector.zernike.max_order = zernike_order;
  o.signature.vector.zernike.radius_scale = radius_scale;
  o.signature.vector.zernike.grid_size = grid;
  o.signature.hu_scaling = static_cast<HuScaling>(hu);
  o.reference_range_m = range;
  return true;
}

}  // namespace

Status SavePoseTable(const PoseTable& table, const std::filesystem::path& path) {
  const std::vector<PoseEntry>& entries = table.entries();
  std::string out(kMagic);
  Put<int32_t>(out, kVersion);
  PutOptions(out, table.options());
  Put<uint64_t>(out, entries.size());
  Put<uint64_t>(out, table.signature().size());
  for (const PoseEntry& e : entries) {
    Put<int32_t>(out, e.object_index);
    Put<double>(out, e.angles.pitch_deg);
    Put<double>(out, e.angles.yaw_deg);
    Put<double>(out, e.angles.roll_deg);
    Put<double>(out, e.theta_rad);
    Put<double>(out, e.m00);
    for (const double v : e.signature) Put<double>(out, v);
  }
  return WriteFileAtomic(path, out);
}

StatusOr<std::unique_ptr<PoseTable>> LoadPoseTable(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) return FileError(path, "cannot open pose table");
  const std::string bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  if (file.bad()) return FileError(path, "read failed");
  if (bytes.compare(0, kMagic.size(), kMagic) != 0) {
    return FileError(path, "not a pose table (no UAVTBPLT header)");
  }
  Reader in(std::string_view{bytes}.substr(kMagic.size()));
  int32_t version = 0;
  if (!in.Get(version)) return FileError(path, "truncated header");
  if (version != kVersion) {
    return FileError(path, "pose table format version " + std::to_string(version) +
                               ", this build reads " + std::to_string(kVersion));
  }
  PoseTableOptions options;
  uint64_t count = 0, length = 0;
  if (!GetOptions(in, options) || !in.Get(count) || !in.Get(length)) {
    return FileError(path, "truncated header");
  }
  StatusOr<std::unique_ptr<PoseTable>> table = CreatePoseTable(options);
  if (!table.ok()) return FileError(path, "bad options: " + table.status().message());
  if (length != (*table)->signature().size()) {
    return FileError(path, "signature length " + std::to_string(length) + ", the options give " +
                               std::to_string((*table)->signature().size()));
  }
  const uint64_t entry_bytes = kEntryHeaderBytes + length * sizeof(double);
  if (count > in.remaining() / entry_bytes || in.remaining() != count * entry_bytes) {
    return FileError(path, std::to_string(count) + " entries of " + std::to_string(entry_bytes) +
                               " bytes need " + std::to_string(count * entry_bytes) +
                               " bytes, the file has " + std::to_string(in.remaining()));
  }
  for (uint64_t k = 0; k < count; ++k) {
    PoseEntry e;
    int32_t index = 0;
    in.Get(index);
    in.Get(e.angles.pitch_deg);
    in.Get(e.angles.yaw_deg);
    in.Get(e.angles.roll_deg);
    in.Get(e.theta_rad);
    in.Get(e.m00);
    e.object_index = index;
    e.signature.resize(length);
    for (double& v : e.signature) in.Get(v);
    if (Status s = (*table)->AddEntry(std::move(e)); !s.ok()) {
      return FileError(path, "entry " + std::to_string(k) + ": " + s.message());
    }
  }
  return table;
}

}  // namespace uavtb::perception

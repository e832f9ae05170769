#include "sensors/io/scan_log.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "base/atomic_file.h"
#include "base/input_error.h"
#include "base/number_text.h"
#include "base/pose_config.h"

namespace footfall {

namespace {

constexpr const char* kColumns[] = {
    "sensor_id", "sensor",     "scan",       "t_s",        "beam",          "azimuth_deg",
    "range_m",   "intensity",  "has_return", "x_s_m",      "y_s_m",         "z_s_m",
    "x_w_m",     "y_w_m",      "z_w_m",      "label_kind", "label_id",      "sensor_x_m",
    "sensor_y_m", "sensor_z_m", "sensor_roll_deg", "sensor_pitch_deg", "sensor_yaw_deg"};
constexpr int kNumColumns = sizeof(kColumns) / sizeof(kColumns[0]);

HitKind KindFromName(const std::string& name, bool* ok) {
  for (HitKind k : {HitKind::kNothing, HitKind::kStatic, HitKind::kPerson, HitKind::kVehicle,
                    HitKind::kUnknown}) {
    if (name == HitKindName(k)) {
      *ok = true;
      return k;
    }
  }
  *ok = false;
  return HitKind::kUnknown;
}

}  // namespace

struct ScanLogWriter::Impl {
  AtomicFile file;
  explicit Impl(const std::filesystem::path& path) : file(path) {}
};

ScanLogWriter::ScanLogWriter(const std::filesystem::path& file)
    : impl_(std::make_unique<Impl>(file)) {
  std::ostream& s = impl_->file.stream();
  for (int i = 0; i < kNumColumns; ++i) s << (i ? "," : "") << kColumns[i];
  s << "\n";
}

ScanLogWriter::~ScanLogWriter() = default;

void ScanLogWriter::Write(const LaserScan& scan) {
  std::ostream& s = impl_->file.stream();
  const PoseConfig X = PoseConfig::FromIsometry(scan.X_WS);
  const std::string pose = ShortestText(X.position_m.x()) + "," + ShortestText(X.position_m.y()) +
                           "," + ShortestText(X.position_m.z()) + "," + ShortestText(X.roll_deg) +
                           "," + ShortestText(X.pitch_deg) + "," + ShortestText(X.yaw_deg);
  for (const LaserReturn& r : scan.returns) {
    s << scan.sensor_id << ',' << scan.sensor_name << ',' << scan.index << ','
      << ShortestText(r.t_s) << ',' << r.beam << ',' << ShortestText(r.azimuth_deg) << ','
      << ShortestText(r.range_m) << ',' << static_cast<int>(r.intensity) << ','
      << (r.has_return ? 1 : 0);
    for (const Eigen::Vector3d* p : {&r.p_S, &r.p_W}) {
      for (int i = 0; i < 3; ++i) s << ',' << ShortestText((*p)[i]);
    }
    s << ',' << HitKindName(r.label.kind) << ',' << r.label.id << ',' << pose << '\n';
  }
}

void ScanLogWriter::Commit() { impl_->file.Commit(); }

std::vector<LaserScan> ReadScanLog(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot open the scan log");
  std::string line;
  std::getline(in, line);
  std::map<std::string, int> index;
  {
    std::stringstream header(line);
    std::string name;
    for (int i = 0; std::getline(header, name, ','); ++i) index[name] = i;
  }
  std::array<int, kNumColumns> at{};
  for (int i = 0; i < kNumColumns; ++i) {
    auto it = index.find(kColumns[i]);
    if (it == index.end()) {
      throw InputError(Located(file.string(), 1, 0,
                               std::string("no column '") + kColumns[i] +
                                   "'; expected a footfall scan log header"));
    }
    at[i] = it->second;
  }
  std::vector<LaserScan> scans;
  std::vector<std::string> fields;
  for (int line_no = 2; std::getline(in, line); ++line_no) {
    if (line.empty()) continue;
    fields.clear();
    std::stringstream row(line);
    std::string f;
    while (std::getline(row, f, ',')) fields.push_back(f);
    if (fields.size() < index.size()) {
      throw InputError(Located(file.string(), line_no, 0,
                               std::to_string(fields.size()) + " fields; expected " +
                                   std::to_string(index.size())));
    }
    auto number = [&](int column) {
      const std::string& text = fields[at[column]];
      double v = 0.0;
      const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
      if (ec != std::errc() || end != text.data() + text.size()) {
        throw InputError(Located(file.string(), line_no, 0,
                                 std::string(kColumns[column]) + ": '" + text +
                                     "' is not a number; expected a number"));
      }
      return v;
    };
    const int sensor_id = static_cast<int>(number(0));
    const auto scan_index = static_cast<std::int64_t>(number(2));
    if (scans.empty() || scans.back().index != scan_index ||
        scans.back().sensor_id != sensor_id) {
      LaserScan scan;
      scan.sensor_id = sensor_id;
      scan.sensor_name = fields[at[1]];
      scan.index = scan_index;
      const PoseConfig pose{.position_m = {number(17), number(18), number(19)},
                            .roll_deg = number(20),
                            .pitch_deg = number(21),
                            .yaw_deg = number(22)};
      scan.X_WS = pose.ToIsometry();
      scan.t_start_s = number(3);
      scan.angle_min_deg = number(5);
      scans.push_back(std::move(scan));
    }
    LaserScan& scan = scans.back();
    LaserReturn r;
    r.t_s = number(3);
    r.beam = static_cast<int>(number(4));
    r.azimuth_deg = number(5);
    r.range_m = number(6);
    r.intensity = static_cast<std::uint8_t>(number(7));
    r.has_return = number(8) != 0.0;
    r.p_S = {number(9), number(10), number(11)};
    r.p_W = {number(12), number(13), number(14)};
    bool ok = false;
    r.label.kind = KindFromName(fields[at[15]], &ok);
    if (!ok) {
      throw InputError(Located(file.string(), line_no, 0,
                               "label_kind: '" + fields[at[15]] +
                                   "'; expected nothing, static, person, vehicle or unknown"));
    }
    r.label.id = static_cast<int>(number(16));
    if (scan.returns.size() == 1) scan.angle_increment_deg = r.azimuth_deg - scan.angle_min_deg;
    scan.t_end_s = r.t_s;
    scan.returns.push_back(r);
  }
  return scans;
}

}  // namespace footfall

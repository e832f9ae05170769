#include "sensors/io/velodyne_pcap.h"

#include <pcap/pcap.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstring>
#include <ctime>
#include <fstream>
#include <optional>

#include "base/atomic_file.h"
#include "base/check.h"
#include "base/input_error.h"
#include "base/number_text.h"

namespace footfall {

namespace {

constexpr std::uint16_t kUpperBlock = 0xEEFF;
constexpr std::uint16_t kLowerBlock = 0xDDFF;
constexpr int kDataPort = 2368;
constexpr std::size_t kHeaderBytes = 14 + 20 + 8;  // Ethernet, IPv4, UDP
// HDL-64E S2: 1 / (6 * 3472) s per column (Hdl64eConfig); HDL-32E: 46.08 us per
// column, 1.152 us per laser (HDL-32E user's manual).
constexpr double kHdl64eColumnS = 1.0 / (6.0 * 3472.0);
constexpr double kHdl32eColumnS = 46.08e-6;
constexpr double kHdl32eLaserS = 1.152e-6;

void PutU16(std::uint8_t* p, std::uint16_t v) {
  p[0] = static_cast<std::uint8_t>(v & 0xFF);
  p[1] = static_cast<std::uint8_t>(v >> 8);
}
void PutU32(std::uint8_t* p, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<std::uint8_t>((v >> (8 * i)) & 0xFF);
}
std::uint16_t GetU16(const std::uint8_t* p) {
  return static_cast<std::uint16_t>(p[0] | (p[1] << 8));
}
std::uint32_t GetU32(const std::uint8_t* p) {
  return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
         (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
}

std::uint32_t EncodeLabel(const HitLabel& label) {
  const auto kind = static_cast<std::uint32_t>(label.kind == HitKind::kUnknown ? HitKind::kNothing
                                                                                : label.kind);
  return kind << 28 | (static_cast<std::uint32_t>(label.id) & 0x0FFFFFFFu);
}
HitLabel DecodeLabel(std::uint32_t v) {
  const std::uint32_t kind = v >> 28;
  return {kind <= 3 ? static_cast<HitKind>(kind) : HitKind::kUnknown,
          static_cast<int>(v & 0x0FFFFFFFu)};
}

// The status pair of packet `packet` sent at Unix time `unix_s` (see header).
std::pair<std::uint8_t, std::uint8_t> Status(std::int64_t packet, double unix_s) {
  static constexpr char kTypes[] = {'H', 'M', 'S', 'D', 'N', 'Y', 'G', 'T', 'V'};
  const char type = kTypes[packet % 9];
  const std::time_t seconds = static_cast<std::time_t>(std::floor(unix_s));
  std::tm utc{};
  gmtime_r(&seconds, &utc);
  int value = 0;
  switch (type) {
    case 'H': value = utc.tm_hour; break;
    case 'M': value = utc.tm_min; break;
    case 'S': value = utc.tm_sec; break;
    case 'D': value = utc.tm_mday; break;
    case 'N': value = utc.tm_mon + 1; break;
    case 'Y': value = utc.tm_year % 100; break;
    case 'G': value = 'V'; break;  // no GPS fix
    case 'T': value = 25; break;   // degrees celsius
    case 'V': value = 0x10; break; // firmware version
  }
  return {static_cast<std::uint8_t>(type), static_cast<std::uint8_t>(value)};
}

std::filesystem::path Temporary(const std::filesystem::path& target) {
  return target.string() + ".tmp-" + std::to_string(::getpid());
}

}  // namespace

VelodynePayload EncodeHdl64ePayload(const std::array<VelodyneColumn, 6>& columns,
                                    std::uint32_t us_past_hour, std::uint8_t status_type,
                                    std::uint8_t status_value) {
  VelodynePayload p{};
  for (int c = 0; c < 6; ++c) {
    for (int half = 0; half < 2; ++half) {
      std::uint8_t* block = p.data() + 100 * (2 * c + half);
      PutU16(block, half == 0 ? kUpperBlock : kLowerBlock);
      PutU16(block + 2, columns[c].rotation_hundredths_deg);
      for (int ch = 0; ch < 32; ++ch) {
        const int laser = 32 * half + ch;
        PutU16(block + 4 + 3 * ch, columns[c].raw_distance[laser]);
        block[4 + 3 * ch + 2] = columns[c].intensity[laser];
      }
    }
  }
  PutU32(p.data() + 1200, us_past_hour);
  p[1204] = status_type;
  p[1205] = status_value;
  return p;
}

std::vector<std::uint8_t> VelodyneFrame(const VelodynePayload& payload) {
  std::vector<std::uint8_t> f(kHeaderBytes + payload.size(), 0);
  // Ethernet II: broadcast from the sensor's MAC (Velodyne's OUI 60:76:88), IPv4.
  const std::uint8_t mac[12] = {0xff, 0xff, 0xff, 0xff, 0xff, 0xff,
                                0x60, 0x76, 0x88, 0x00, 0x00, 0x01};
  std::memcpy(f.data(), mac, 12);
  f[12] = 0x08;
  f[13] = 0x00;
  // IPv4: 20-byte header, don't fragment, TTL 255, UDP, 192.168.1.201 to broadcast.
  std::uint8_t* ip = f.data() + 14;
  const std::uint16_t ip_length = 20 + 8 + payload.size();
  const std::uint8_t ip_header[20] = {0x45, 0x00, static_cast<std::uint8_t>(ip_length >> 8),
                                      static_cast<std::uint8_t>(ip_length & 0xFF), 0x00, 0x00,
                                      0x40, 0x00, 0xff, 0x11, 0x00, 0x00, 192, 168, 1, 201,
                                      255, 255, 255, 255};
  std::memcpy(ip, ip_header, 20);
  std::uint32_t sum = 0;
  for (int i = 0; i < 20; i += 2) sum += (ip[i] << 8) | ip[i + 1];
  while (sum >> 16) sum = (sum & 0xFFFF) + (sum >> 16);
  const auto checksum = static_cast<std::uint16_t>(~sum);
  ip[10] = static_cast<std::uint8_t>(checksum >> 8);
  ip[11] = static_cast<std::uint8_t>(checksum & 0xFF);
  // UDP 2368 -> 2368, no checksum (optional over IPv4), as the sensor sends it.
  std::uint8_t* udp = ip + 20;
  const std::uint16_t udp_length = 8 + payload.size();
  const std::uint8_t udp_header[8] = {kDataPort >> 8, kDataPort & 0xFF, kDataPort >> 8,
                                      kDataPort & 0xFF, static_cast<std::uint8_t>(udp_length >> 8),
                                      static_cast<std::uint8_t>(udp_length & 0xFF), 0, 0};
  std::memcpy(udp, udp_header, 8);
  std::memcpy(udp + 8, payload.data(), payload.size());
  return f;
}

struct VelodynePcapWriter::Impl {
  std::filesystem::path pcap_target, labels_target, pcap_temp, labels_temp;
  VelodyneCalibration calibration;
  double start_unix_s{0.0};
  pcap_t* dead{nullptr};
  pcap_dumper_t* dumper{nullptr};
  std::ofstream labels;
  bool committed{false};
  std::int64_t packets{0};
  // Columns waiting for a whole packet.
  std::vector<VelodyneColumn> columns;
  std::vector<std::array<std::uint32_t, 64>> column_labels;
  std::vector<double> column_t_s;

  void Close() {
    if (dumper) pcap_dump_close(dumper);
    dumper = nullptr;
    if (dead) pcap_close(dead);
    dead = nullptr;
  }

  void Flush() {
    while (columns.size() >= 6) {
      std::array<VelodyneColumn, 6> six;
      std::copy(columns.begin(), columns.begin() + 6, six.begin());
      const double unix_s = start_unix_s + column_t_s[0];
      const double past_hour_s = std::fmod(unix_s, 3600.0);
      const auto [type, value] = Status(packets, unix_s);
      const VelodynePayload payload = EncodeHdl64ePayload(
          six, static_cast<std::uint32_t>(std::floor(past_hour_s * 1e6)), type, value);
      const std::vector<std::uint8_t> frame = VelodyneFrame(payload);
      pcap_pkthdr header{};
      const double whole_s = std::floor(unix_s);
      header.ts.tv_sec = static_cast<time_t>(whole_s);
      header.ts.tv_usec = static_cast<suseconds_t>(std::floor((unix_s - whole_s) * 1e6));
      header.caplen = header.len = static_cast<bpf_u_int32>(frame.size());
      pcap_dump(reinterpret_cast<u_char*>(dumper), &header, frame.data());
      // Labels in packet order: block (upper, lower per column), channel.
      std::array<std::uint8_t, 384 * 4> bytes{};
      for (int c = 0; c < 6; ++c) {
        for (int laser = 0; laser < 64; ++laser) {
          const int block = 2 * c + laser / 32, channel = laser % 32;
          PutU32(bytes.data() + 4 * (32 * block + channel), column_labels[c][laser]);
        }
      }
      labels.write(reinterpret_cast<const char*>(bytes.data()), bytes.size());
      columns.erase(columns.begin(), columns.begin() + 6);
      column_labels.erase(column_labels.begin(), column_labels.begin() + 6);
      column_t_s.erase(column_t_s.begin(), column_t_s.begin() + 6);
      ++packets;
    }
  }
};

VelodynePcapWriter::VelodynePcapWriter(const std::filesystem::path& pcap_file,
                                       const std::filesystem::path& labels_file,
                                       const VelodyneCalibration& calibration,
                                       double start_unix_s)
    : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.pcap_target = pcap_file;
  s.labels_target = labels_file;
  s.pcap_temp = Temporary(pcap_file);
  s.labels_temp = Temporary(labels_file);
  s.calibration = calibration;
  s.start_unix_s = start_unix_s;
  s.dead = pcap_open_dead(DLT_EN10MB, 65535);
  FOOTFALL_CHECK(s.dead != nullptr);
  s.dumper = pcap_dump_open(s.dead, s.pcap_temp.c_str());
  if (s.dumper == nullptr) {
    const std::string why = pcap_geterr(s.dead);
    s.Close();
    throw InputError(pcap_file.string() + ": cannot create the capture (" + why + ")");
  }
  s.labels.open(s.labels_temp, std::ios::binary);
  if (!s.labels) {
    s.Close();
    std::filesystem::remove(s.pcap_temp);
    throw InputError(labels_file.string() + ": cannot create the label file");
  }
}

VelodynePcapWriter::~VelodynePcapWriter() {
  Impl& s = *impl_;
  s.Close();
  if (!s.committed) {
    std::error_code ignored;
    s.labels.close();
    std::filesystem::remove(s.pcap_temp, ignored);
    std::filesystem::remove(s.labels_temp, ignored);
  }
}

void VelodynePcapWriter::Write(const LaserSweep& sweep) {
  Impl& s = *impl_;
  FOOTFALL_CHECK(sweep.num_lasers == 64 && !s.committed);
  for (int c = 0; c < sweep.num_columns(); ++c) {
    VelodyneColumn column;
    std::array<std::uint32_t, 64> labels{};
    const LaserReturn& first = sweep.returns[static_cast<std::size_t>(c) * 64];
    column.rotation_hundredths_deg = static_cast<std::uint16_t>(std::lround(first.azimuth_deg * 100.0) % 36000);
    for (int k = 0; k < 64; ++k) {
      const LaserReturn& r = sweep.returns[static_cast<std::size_t>(c) * 64 + k];
      const int laser = r.beam;
      labels[laser] = EncodeLabel(r.label);
      if (!r.has_return) continue;
      const double raw = std::round((r.range_m - s.calibration.lasers[laser].dist_correction_m) /
                                    s.calibration.distance_resolution_m);
      column.raw_distance[laser] = static_cast<std::uint16_t>(std::clamp(raw, 1.0, 65535.0));
      column.intensity[laser] = r.intensity;
    }
    s.columns.push_back(column);
    s.column_labels.push_back(labels);
    s.column_t_s.push_back(first.t_s);
  }
  s.Flush();
}

std::int64_t VelodynePcapWriter::packets() const { return impl_->packets; }

void VelodynePcapWriter::Commit() {
  Impl& s = *impl_;
  FOOTFALL_CHECK(!s.committed);
  const bool pcap_ok = pcap_dump_flush(s.dumper) == 0;
  s.Close();
  s.labels.close();
  if (!pcap_ok || !s.labels) {
    throw InputError(s.pcap_target.string() + ": could not write the capture or its labels");
  }
  std::filesystem::rename(s.pcap_temp, s.pcap_target);
  std::filesystem::rename(s.labels_temp, s.labels_target);
  s.committed = true;
}

void ReadVelodynePcap(const std::filesystem::path& pcap_file,
                      const VelodyneCalibration& calibration,
                      const VelodynePcapReadOptions& options,
                      const std::function<void(LaserSweep&&)>& on_sweep) {
  const auto PoseAt = [&](double t_s) {
    return options.trajectory.empty() ? options.X_WS : options.trajectory.PoseAt(t_s);
  };
  const int lasers = calibration.num_lasers();
  if (lasers != 64 && lasers != 32) {
    throw InputError(pcap_file.string() + ": the calibration has " + std::to_string(lasers) +
                     " lasers; expected 64 (HDL-64E) or 32 (HDL-32E)");
  }
  char error[PCAP_ERRBUF_SIZE];
  pcap_t* pcap = pcap_open_offline(pcap_file.c_str(), error);
  if (pcap == nullptr) {
    throw InputError(pcap_file.string() + ": cannot read the capture (" + error +
                     "); expected a libpcap file of Velodyne packets");
  }
  struct Closer {
    pcap_t* p;
    ~Closer() { pcap_close(p); }
  } closer{pcap};
  if (pcap_datalink(pcap) != DLT_EN10MB) {
    throw InputError(pcap_file.string() + ": link type " + std::to_string(pcap_datalink(pcap)) +
                     "; expected Ethernet (1)");
  }
  // The labels are read packet by packet beside the capture (384 per packet),
  // so that memory does not grow with the file; a packet past the end of the
  // label file has unknown labels.
  std::ifstream labels_in;
  if (!options.labels_file.empty()) {
    labels_in.open(options.labels_file, std::ios::binary);
    if (!labels_in) {
      throw InputError(options.labels_file.string() + ": cannot open the label file");
    }
  }
  std::array<std::uint8_t, 4 * 384> label_bytes{};
  std::size_t packet_labels = 0;  // labels of the current packet that were read

  // The sweep being filled; handed on when the next one starts.
  std::optional<LaserSweep> sweep;
  std::int64_t sweeps = 0;
  int last_rotation = -1;
  std::int64_t packet_index = 0;
  pcap_pkthdr* header = nullptr;
  const u_char* data = nullptr;
  int status = 0;
  while ((status = pcap_next_ex(pcap, &header, &data)) == 1) {
    // Ethernet II carrying IPv4 carrying UDP to the data port with a full payload.
    if (header->caplen < kHeaderBytes || data[12] != 0x08 || data[13] != 0x00) continue;
    const std::size_t ihl = static_cast<std::size_t>(data[14] & 0x0F) * 4;
    if (data[14 + 9] != 17 || header->caplen < 14 + ihl + 8 + 1206) continue;
    const u_char* udp = data + 14 + ihl;
    if (((udp[2] << 8) | udp[3]) != kDataPort || ((udp[4] << 8) | udp[5]) != 8 + 1206) continue;
    const std::uint8_t* payload = udp + 8;

    const double record_s = header->ts.tv_sec + header->ts.tv_usec * 1e-6;
    double packet_s = std::floor(record_s / 3600.0) * 3600.0 + GetU32(payload + 1200) * 1e-6;
    if (packet_s - record_s > 1800.0) packet_s -= 3600.0;
    if (packet_s - record_s < -1800.0) packet_s += 3600.0;

    packet_labels = 0;
    if (labels_in.is_open()) {
      labels_in.read(reinterpret_cast<char*>(label_bytes.data()), label_bytes.size());
      packet_labels = static_cast<std::size_t>(labels_in.gcount()) / 4;
    }
    const int columns = lasers == 64 ? 6 : 12;
    for (int c = 0; c < columns; ++c) {
      const int rotation = GetU16(payload + 100 * (lasers == 64 ? 2 * c : c) + 2);
      if (rotation < last_rotation || !sweep) {
        if (sweep) on_sweep(std::move(*sweep));
        sweep.emplace();
        sweep->sensor_id = options.sensor_id;
        sweep->index = sweeps++;
        sweep->num_lasers = lasers;
      }
      last_rotation = rotation;
      LaserSweep& current = *sweep;
      for (int k = 0; k < lasers; ++k) {
        // Firing order: HDL-64E upper i with lower i + 32; HDL-32E 0..31.
        const int laser = lasers == 64 ? k / 2 + 32 * (k % 2) : k;
        const int block = lasers == 64 ? 2 * c + laser / 32 : c;
        const int channel = laser % 32;
        const std::uint8_t* b = payload + 100 * block;
        const std::uint16_t id = GetU16(b);
        const std::uint16_t expected = lasers == 64 && laser >= 32 ? kLowerBlock : kUpperBlock;
        if (id != expected) {
          throw InputError(pcap_file.string() + ": packet " + std::to_string(packet_index) +
                           " block " + std::to_string(block) + " has id 0x" +
                           [&] {
                             char hex[8];
                             std::snprintf(hex, sizeof hex, "%04X", id);
                             return std::string(hex);
                           }() +
                           "; expected 0x" + (expected == kUpperBlock ? "EEFF" : "DDFF") +
                           " for a " + std::to_string(lasers) + "-laser calibration");
        }
        LaserReturn r;
        r.t_s = lasers == 64 ? packet_s + c * kHdl64eColumnS + channel * kHdl64eColumnS / 32
                             : packet_s + c * kHdl32eColumnS + channel * kHdl32eLaserS;
        r.beam = laser;
        r.azimuth_deg = rotation / 100.0;
        const std::uint16_t raw = GetU16(b + 4 + 3 * channel);
        r.intensity = b[4 + 3 * channel + 2];
        const std::size_t label_index = static_cast<std::size_t>(32 * block + channel);
        r.label = label_index < packet_labels
                      ? DecodeLabel(GetU32(label_bytes.data() + 4 * label_index))
                      : HitLabel{HitKind::kUnknown, 0};
        if (raw != 0) {
          r.has_return = true;
          r.range_m = raw * calibration.distance_resolution_m +
                      calibration.lasers[laser].dist_correction_m;
          r.p_S = calibration.PointAt(laser, r.azimuth_deg, r.range_m);
          r.p_W = PoseAt(r.t_s) * r.p_S;
        }
        if (current.returns.empty()) {
          current.t_start_s = r.t_s;
          current.X_WS = PoseAt(r.t_s);
        }
        current.t_end_s = std::max(current.t_end_s, r.t_s);
        current.returns.push_back(r);
      }
    }
    ++packet_index;
  }
  if (status == PCAP_ERROR) {
    throw InputError(pcap_file.string() + ": " + pcap_geterr(pcap) + " after packet " +
                     std::to_string(packet_index));
  }
  if (sweep) on_sweep(std::move(*sweep));
}

std::vector<LaserSweep> ReadVelodynePcap(const std::filesystem::path& pcap_file,
                                         const VelodyneCalibration& calibration,
                                         const VelodynePcapReadOptions& options) {
  std::vector<LaserSweep> sweeps;
  ReadVelodynePcap(pcap_file, calibration, options,
                   [&](LaserSweep&& sweep) { sweeps.push_back(std::move(sweep)); });
  return sweeps;
}

void WriteVelodyneCalibrationYaml(const VelodyneCalibration& c,
                                  const std::filesystem::path& file) {
  AtomicFile out(file);
  std::ostream& s = out.stream();
  s << "# Velodyne calibration written by footfall (ROS velodyne driver format; SI units,\n"
       "# radians).\n";
  s << "distance_resolution: " << ShortestText(c.distance_resolution_m) << "\n";
  s << "num_lasers: " << c.num_lasers() << "\n";
  s << "lasers:\n";
  for (const VelodyneLaser& l : c.lasers) {
    s << "- {laser_id: " << l.id << ", rot_correction: " << ShortestText(l.rot_correction_rad)
      << ", vert_correction: " << ShortestText(l.vert_correction_rad)
      << ", dist_correction: " << ShortestText(l.dist_correction_m)
      << ", dist_correction_x: " << ShortestText(l.dist_correction_x_m)
      << ", dist_correction_y: " << ShortestText(l.dist_correction_y_m)
      << ", vert_offset_correction: " << ShortestText(l.vert_offset_m)
      << ", horiz_offset_correction: " << ShortestText(l.horiz_offset_m)
      << ", focal_distance: " << ShortestText(l.focal_distance_m)
      << ", focal_slope: " << ShortestText(l.focal_slope) << ", min_intensity: " << l.min_intensity
      << ", max_intensity: " << l.max_intensity << "}\n";
  }
  out.Commit();
}

}  // namespace footfall

#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <vector>

#include "sensors/stream/laser_return.h"
#include "sensors/stream/mount_trajectory.h"
#include "sensors/stream/velodyne_calibration.h"

namespace footfall {

/// Velodyne UDP data packets, as the HDL-64E S2 (user's manual, "Packet
/// Format") and the HDL-32E send them, in libpcap capture files.
///
/// A data packet is an Ethernet II / IPv4 / UDP frame from the sensor
/// (192.168.1.201, port 2368) to the broadcast address (port 2368), checksum 0,
/// with a 1206-byte payload of 12 blocks of 100 bytes and 6 trailing bytes:
///
///   block:  uint16 block id (0xEEFF: upper lasers 0-31, 0xDDFF: lower lasers
///           32-63; the HDL-32E sends 0xEEFF only), uint16 rotation in
///           0.01 degree, then 32 x (uint16 distance in distance_resolution
///           units, 0 for no return; uint8 intensity)
///   tail:   uint32 timestamp in microseconds past the hour, uint8 status type,
///           uint8 status value
///
/// all little-endian. The HDL-64E's 12 blocks are 6 columns, each an upper and
/// a lower block at the same rotation (hence 3472 packets per second, see
/// Hdl64eConfig); the HDL-32E's are 12 columns of 32 lasers, 46.08 us apart,
/// its lasers 1.152 us apart (HDL-32E user's manual, "Laser Timing").
///
/// The status bytes cycle, one pair per packet, through the HDL-64E S2's
/// sequence: 'H' hours, 'M' minutes, 'S' seconds, 'D' day, 'N' month, 'Y' year
/// (of the packet's time), 'G' GPS status ('V': no fix, as from a simulator),
/// 'T' temperature (celsius), 'V' firmware version.
///
/// Time. A packet's timestamp is the time of its first firing. footfall writes
/// the scenario clock as Unix time (t_s = 0 is 1970-01-01T00:00:00Z plus
/// `start_unix_s`), in the pcap record header and, modulo the hour, in the
/// packet; the reader rebuilds each firing's time from the record's hour and the
/// packet's microseconds (so a real capture reads as Unix time) and the timing
/// above.

/// The bytes of one data packet's UDP payload.
using VelodynePayload = std::array<std::uint8_t, 1206>;

/// One column of an HDL-64E packet as it goes on the wire: the encoder
/// rotation and per laser the raw distance and intensity.
struct VelodyneColumn {
  std::uint16_t rotation_hundredths_deg{0};
  std::array<std::uint16_t, 64> raw_distance{};
  std::array<std::uint8_t, 64> intensity{};
};

/// The payload of 6 HDL-64E columns with the given timestamp and status pair.
VelodynePayload EncodeHdl64ePayload(const std::array<VelodyneColumn, 6>& columns,
                                    std::uint32_t us_past_hour, std::uint8_t status_type,
                                    std::uint8_t status_value);
/// The Ethernet/IPv4/UDP frame around a payload (1248 bytes).
std::vector<std::uint8_t> VelodyneFrame(const VelodynePayload& payload);

/// Writes HDL-64E sweeps as a capture file of data packets, plus a label side
/// file: `LABELS` holds, per packet in order, 12 x 32 little-endian uint32
/// labels (block, then channel), each kind << 28 | id with kind 0 nothing,
/// 1 static element, 2 person, 3 vehicle (HitKind). Both appear atomically at
/// Commit (temporary files renamed; none left behind on failure).
///
/// Feed the sweeps of one sensor in order; columns are packed six to a packet
/// across sweep boundaries, and a last packet that would be short is not
/// written (a real sensor only sends whole packets).
class VelodynePcapWriter {
 public:
  /// @throws InputError if the files cannot be created.
  VelodynePcapWriter(const std::filesystem::path& pcap_file,
                     const std::filesystem::path& labels_file,
                     const VelodyneCalibration& calibration, double start_unix_s = 0.0);
  ~VelodynePcapWriter();
  VelodynePcapWriter(const VelodynePcapWriter&) = delete;
  VelodynePcapWriter& operator=(const VelodynePcapWriter&) = delete;

  /// @pre sweep.num_lasers == 64 and the returns came from this calibration.
  void Write(const LaserSweep& sweep);
  /// @throws InputError if the data could not be written.
  void Commit();
  std::int64_t packets() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

struct VelodynePcapReadOptions {
  /// Label side file written with the capture; empty: labels are kUnknown.
  std::filesystem::path labels_file;
  int sensor_id{0};
  /// The sensor's pose, for p_W.
  Eigen::Isometry3d X_WS{Eigen::Isometry3d::Identity()};
  /// A moving mount (a run's trajectory_NAME.csv, on the capture's clock):
  /// when given, X_WS is unused, each return's p_W is placed with the pose at
  /// its own time and each sweep's X_WS is the pose at its first firing.
  MountTrajectory trajectory{};
};

/// Reads every data packet (UDP port 2368, 1206-byte payload; other packets,
/// such as the position packets on port 8308, are skipped) into sweeps, split
/// where the rotation wraps from 359.99 to 0, through `calibration` with the
/// manual's conversion (VelodyneCalibration). A 64-laser calibration reads
/// HDL-64E packets, a 32-laser one HDL-32E packets. The first and last sweep
/// of a capture are usually partial revolutions; they are returned as they are.
/// @throws InputError naming the file for an unreadable capture or a block id
/// that does not fit the calibration.
std::vector<LaserSweep> ReadVelodynePcap(const std::filesystem::path& pcap_file,
                                         const VelodyneCalibration& calibration,
                                         const VelodynePcapReadOptions& options = {});
/// The same, handing each sweep to `on_sweep` as soon as it is complete, in
/// order, instead of keeping them all: memory stays one sweep (an HDL-64E's
/// minute is 80 million returns, 8 GB as LaserReturns). Sweeps handed on
/// before an error was found stay handed on. @throws as above.
void ReadVelodynePcap(const std::filesystem::path& pcap_file,
                      const VelodyneCalibration& calibration,
                      const VelodynePcapReadOptions& options,
                      const std::function<void(LaserSweep&&)>& on_sweep);

/// Writes a calibration in the ROS-style YAML (readable by
/// ReadVelodyneCalibration), as the table that goes with a written capture.
void WriteVelodyneCalibrationYaml(const VelodyneCalibration& calibration,
                                  const std::filesystem::path& file);

}  // namespace footfall

// Journal throughput (#8): how many seconds of a session with a 75 Hz lidar (361 beams),
// 50 Hz odometry and a 10 Hz 640×480 camera the journal writer stores per second of wall time,
// with the default JPEG coding and with PNG. The target is at least 10× real time.
//
// usage: bench_session_journal [SECONDS_OF_DATA=60] [DIR=/tmp] [FORMAT=jpeg|png|raw]
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>

#include "core/io/journal_writer.h"
#include "core/io/session_store.h"

using namespace cicerone;
using Clock = std::chrono::steady_clock;

namespace {

/// A camera-like picture: smooth shading and sensor noise (noise is what makes JPEG work).
std::shared_ptr<const sensors::RgbImage> picture(std::mt19937& rng, int frame) {
  auto image = std::make_shared<sensors::RgbImage>(640, 480);
  std::normal_distribution<double> noise(0.0, 4.0);
  for (int y = 0; y < 480; ++y)
    for (int x = 0; x < 640; ++x)
      for (int c = 0; c < 3; ++c) {
        const double v = 128 + 60 * std::sin((x + 7 * frame) / (40.0 + 10 * c)) * std::cos(y / 55.0) + noise(rng);
        image->row(y)[3 * x + c] = std::uint8_t(std::clamp(v, 0.0, 255.0));
      }
  return image;
}

}  // namespace

int main(int argc, char** argv) {
  const double seconds = argc > 1 ? std::stod(argv[1]) : 60.0;
  const std::string dir = argc > 2 ? argv[2] : "/tmp";
  const std::string format = argc > 3 ? argv[3] : "jpeg";
  io::JournalWriterOptions options;
  options.images.format = format == "png"   ? io::ImageCoding::Format::Png
                          : format == "raw" ? io::ImageCoding::Format::Raw
                                            : io::ImageCoding::Format::Jpeg;
  const std::string path = dir + "/bench_journal.cicerone";
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(path + suffix);
  if (auto s = io::SessionStore::create(path); !s) {
    std::fprintf(stderr, "%s\n", s.error().message.c_str());
    return 1;
  }
  auto writer = io::JournalWriter::open(path, options);
  if (!writer.ok()) {
    std::fprintf(stderr, "%s\n", writer.error().message.c_str());
    return 1;
  }
  // Pictures are made before the clock starts: the bench measures the journal, not the drawing.
  std::mt19937 rng(1);
  std::vector<std::shared_ptr<const sensors::RgbImage>> pictures;
  for (int i = 0; i < 20; ++i) pictures.push_back(picture(rng, i));

  const long scans = long(seconds * 75), images = long(seconds * 10), odometry = long(seconds * 50);
  const auto t0 = Clock::now();
  long s = 0, i = 0, o = 0;
  while (s < scans || i < images || o < odometry) {
    // In timestamp order, as a source delivers them.
    const double ts = s < scans ? s / 75.0 : 1e18, ti = i < images ? i / 10.0 : 1e18, to = o < odometry ? o / 50.0 : 1e18;
    if (ts <= ti && ts <= to) {
      sensors::LaserScan scan;
      scan.timestamp = ts;
      scan.angle_min = -1.5708f;
      scan.angle_increment = 0.00873f;
      scan.range_max = 80.0f;
      scan.ranges.resize(361);
      for (std::size_t k = 0; k < 361; ++k) scan.ranges[k] = 2.0f + float((k * 7 + s) % 100) * 0.05f;
      (*writer)->record(std::make_shared<const sensors::Message>(std::move(scan)));
      ++s;
    } else if (ti <= to) {
      sensors::CameraFrame frame;
      frame.timestamp = ti;
      frame.image = pictures[std::size_t(i) % pictures.size()];
      (*writer)->record(std::make_shared<const sensors::Message>(std::move(frame)));
      ++i;
    } else {
      sensors::Odometry od;
      od.timestamp = to;
      od.pose = {o * 0.01, 0.0, 0.0};
      (*writer)->record(std::make_shared<const sensors::Message>(od));
      ++o;
    }
  }
  const double queued = std::chrono::duration<double>(Clock::now() - t0).count();
  (*writer)->flush();
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  const auto st = (*writer)->stats();
  const double mb = double(st.bytes) / 1e6;
  std::printf("data:             %.0f s of a session (%ld scans, %ld images %s, %ld odometry)\n", seconds, scans, images,
              format.c_str(), odometry);
  std::printf("written:          %llu records, %.1f MB in %llu transactions (longest %.3f s), %llu failed\n",
              st.records, mb, st.transactions, st.max_transaction_seconds, st.failed_transactions);
  std::printf("wall time:        %.2f s (queueing %.2f s); largest backlog %zu records\n", wall, queued, st.max_backlog);
  std::printf("throughput:       %.1fx real time, %.1f MB/s stored; file %.1f MB\n", seconds / wall, mb / wall,
              double(std::filesystem::file_size(path)) / 1e6);
  return 0;
}

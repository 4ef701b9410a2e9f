#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/sensors/message.h"

namespace cicerone::io {

/// The kind of a journal record, as stored in the session file (never renumber).
enum class MessageKind : int {
  LaserScan = 1,
  Odometry = 2,
  CameraFrame = 3,
  Inclination = 4,
  SonarRing = 5,
  GroundTruth = 6,
  CuratorEvent = 7,
};

MessageKind kindOf(const sensors::Message& message);

/// How camera images are kept in the journal. JPEG at quality 95 is the default: a 640×480
/// frame goes from 900 kB raw to about 50–100 kB, so an hour at 10 Hz is a few GB, not 33;
/// PNG keeps every bit at about 5× the encoding time.
struct ImageCoding {
  enum class Format : std::uint8_t { Raw = 0, Png = 1, Jpeg = 2 };
  Format format = Format::Jpeg;
  int jpeg_quality = 95;
};

/// The record's bytes (the kind is stored beside them). Encoding cannot fail.
std::vector<std::uint8_t> encodeMessage(const sensors::Message& message, const ImageCoding& images = {});

/// Decodes one record; a short, garbled or unknown record is an Error that says what and where
/// (`where` names the file and record, e.g. "tour.cicerone, journal record 1234").
Result<sensors::Message> decodeMessage(MessageKind kind, const std::uint8_t* data, std::size_t size,
                                       const std::string& where);

}  // namespace cicerone::io

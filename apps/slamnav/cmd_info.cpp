// slamnav info: what a log holds, per sensor (class, count, rate, span, gaps,
// stamp problems, scan size and field of view, sensor pose), after the same
// checks every other command applies to its input.
#include <sys/stat.h>

#include <iostream>
#include <optional>

#include "Command.h"
#include "slamnav/common/AtomicFile.h"
#include "slamnav/common/Error.h"
#include "slamnav/common/Progress.h"
#include "slamnav/config/Loader.h"
#include "slamnav/io/MeasurementStream.h"
#include "slamnav/io/ReportFormat.h"

namespace {
using namespace slamnav;

constexpr double kProgressMinBytes = 1e6;  // smaller files finish before a progress line helps

bool bigFile(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && static_cast<double>(st.st_size) >= kProgressMinBytes;
}

bool hasImu(const io::StreamReport& r) {
  for (const auto& l : r.labels)
    if (l.kind == io::SensorKind::Imu) return true;
  return false;
}

/// Streams the whole input; returns the error that stopped it early, if any.
std::optional<std::string> scan(io::MeasurementStream& stream, common::Progress* progress) {
  std::uint64_t n = 0;
  try {
    while (auto m = stream.next()) {
      const bool lidar = m->kind == io::SensorKind::Scan2D || m->kind == io::SensorKind::Cloud3D;
      if (lidar && hasImu(stream.report())) stream.imuBracket(m->stamp_s);
      if (progress && (++n % 128) == 0) progress->update(stream.fractionRead(), n);
    }
  } catch (const common::InputError& e) {
    return std::string(e.what());
  }
  if (progress) progress->update(1.0, n);
  return std::nullopt;
}

int runInfo(const app::Args& raw) {
  const auto args = raw.parse({"config", "out"}, {"json", "quiet"});
  const std::string input = args.positional(0, "INPUT");
  config::Loader loader;
  if (const auto path = args.option("config")) loader = config::Loader(config::IniFile::load(*path));
  const io::IngestParams params = io::loadIngestParams(loader);
  loader.finish();

  io::MeasurementStream stream(input, params);
  std::optional<common::Progress> progress;
  if (!args.flag("quiet") && bigFile(input)) progress.emplace("info", 1.0, "measurements", &std::cerr);
  const auto error = scan(stream, progress ? &*progress : nullptr);
  if (progress) progress->finish();

  const std::string json = io::reportToJson(stream.report());
  std::cout << (args.flag("json") ? json : io::reportToText(stream.report()));
  if (const auto out = args.option("out")) {
    common::ensureDirectory(*out);
    common::writeFileAtomically(*out + "/info.json", json);
    loader.effective().save(*out + "/effective.ini");
  }
  if (error) {
    std::cerr << "slamnav info: error: " << *error << "\n";
    return 1;
  }
  return 0;
}
}  // namespace

SLAMNAV_COMMAND("info", "per-sensor summary of a rawlog or CARMEN log (rates, gaps, stamp problems, fov)",
                "info INPUT [--json] [--config FILE] [--out DIR] [--quiet]", runInfo);

// slamnav convert: CARMEN or rawlog into an observations-only MRPT rawlog
// (true stamps, true scan geometry, odometry as CObservationOdometry), cut
// to a time range and sensor labels, so MRPT's own tools replay our inputs.
#include <iostream>
#include <sstream>

#include "Command.h"
#include "slamnav/common/Error.h"
#include "slamnav/common/Progress.h"
#include "slamnav/common/AtomicFile.h"
#include "slamnav/config/Loader.h"
#include "slamnav/io/LogConverter.h"

namespace {
using namespace slamnav;

std::vector<std::string> splitLabels(const std::string& csv) {
  std::vector<std::string> out;
  std::stringstream ss(csv);
  for (std::string item; std::getline(ss, item, ',');)
    if (!item.empty()) out.push_back(item);
  if (out.empty()) throw common::UsageError("convert: --labels needs at least one label");
  return out;
}

bool isRawlogName(const std::string& p) {
  auto ends = [&](const std::string& s) {
    return p.size() >= s.size() && p.compare(p.size() - s.size(), s.size(), s) == 0;
  };
  return ends(".rawlog") || ends(".rawlog.gz");
}

int runConvert(const app::Args& raw) {
  const auto args = raw.parse({"from", "to", "labels", "config"}, {"no-scan-odometry", "quiet", "salvage"});
  const std::string in = args.positional(0, "IN");
  const std::string out = args.positional(1, "OUT.rawlog");
  if (!isRawlogName(out)) throw common::UsageError("convert: OUT must end in .rawlog or .rawlog.gz, got '" + out + "'");
  io::ConvertOptions options;
  if (const auto f = args.option("from")) options.from = io::parseTimeBound(*f, "--from");
  if (const auto t = args.option("to")) options.to = io::parseTimeBound(*t, "--to");
  if (const auto l = args.option("labels")) options.labels = splitLabels(*l);
  options.scan_odometry = !args.flag("no-scan-odometry");
  options.salvage = args.flag("salvage");

  config::Loader loader;
  if (const auto path = args.option("config")) loader = config::Loader(config::IniFile::load(*path));
  const io::IngestParams params = io::loadIngestParams(loader);
  loader.finish();

  common::Progress progress("convert", 1.0, "measurements", args.flag("quiet") ? nullptr : &std::cerr);
  const auto result = io::convertLog(in, out, params, options,
                                     [&](double f, std::size_t n) { progress.update(f, n); });
  progress.finish();
  // The output is a single file, so its effective configuration sits beside it.
  if (common::fileExists(out)) loader.effective().save(out + ".effective.ini");
  std::cout << out << ": " << result.written << " observations";
  for (const auto& [label, n] : result.written_per_label) std::cout << ", " << label << " " << n;
  std::cout << "\n";
  if (result.report.issue_count)
    std::cout << "input had " << result.report.issue_count << " stamp issues (slamnav info " << in << " lists them)\n";
  if (!result.input_error.empty()) {
    std::cerr << "slamnav convert: error: " << result.input_error << " (kept what was read before it)\n";
    return 1;
  }
  return 0;
}
}  // namespace

SLAMNAV_COMMAND("convert", "CARMEN or rawlog -> MRPT rawlog (observations), with time range and label filters",
                "convert IN OUT.rawlog[.gz] [--from S|+S] [--to S|+S] [--labels A,B] [--config FILE] "
                "[--no-scan-odometry] [--salvage] [--quiet]",
                runConvert);

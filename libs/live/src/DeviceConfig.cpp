#include "slamnav/live/DeviceConfig.h"

#include <mrpt/hwdrivers/CGenericSensor.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <sstream>

#include "ReplaySensor.h"
#include "TrackingConfig.h"
#include "slamnav/config/Loader.h"

namespace slamnav::live {
namespace {

const std::string kPrefix = "device.";
// COpenNI2Sensor's destructor throws when no device is attached (MRPT-NOTES): never built to check keys.
const std::set<std::string> kUnsafeToConstruct = {"COpenNI2Sensor"};

struct KeyCollector {
  std::vector<std::string> keys;
  template <class T, class... R>
  void field(const char* key, T&, R&&...) {
    keys.emplace_back(key);
  }
};

std::vector<std::string> ourKeys() {
  KeyCollector c;
  DeviceParams p;
  p.visit(c);
  return c.keys;
}

std::string location(const config::IniFile& ini, const std::string& section, const std::string& key) {
  const int line = ini.line(section, key);
  return ini.name() + (line > 0 ? ":" + std::to_string(line) : "");
}

/// Our keys of the section only, on their own lines (so errors keep the file's line numbers).
config::IniFile ourPart(const config::IniFile& ini, const std::string& section) {
  const auto mine = ourKeys();
  std::map<int, std::string> lines{{ini.line(section), "[" + section + "]"}};
  for (const auto& k : ini.keys(section))
    if (std::find(mine.begin(), mine.end(), k) != mine.end())
      lines[ini.line(section, k)] = k + " = " + ini.value(section, k).value_or("");
  std::ostringstream text;
  int n = 1;
  for (const auto& [line, content] : lines) {
    for (; n < line; ++n) text << "\n";
    text << content << "\n";
    ++n;
  }
  return config::IniFile::fromString(text.str(), ini.name());
}

std::string driverText(const config::IniFile& ini, const std::string& section, const std::string& name) {
  const auto mine = ourKeys();
  std::ostringstream text;
  text << "[" << section << "]\n";
  bool has_label = false;
  for (const auto& k : ini.keys(section)) {
    if (std::find(mine.begin(), mine.end(), k) != mine.end()) continue;
    has_label = has_label || TrackingConfig::lower(k) == "sensorlabel";
    text << k << " = " << ini.value(section, k).value_or("") << "\n";
  }
  if (!has_label) text << "sensorLabel = " << name << "\n";
  // Our simulated devices resolve their files against the INI's folder.
  text << "slamnav_ini_dir = " << std::filesystem::absolute(ini.name()).parent_path().string() << "\n";
  return text.str();
}

std::string firstLine(const std::string& s) {
  std::string t = s;
  if (const auto m = t.find("Message:"); m != std::string::npos) t = t.substr(m + 8);
  t.erase(0, t.find_first_not_of(" \t\n"));
  const auto nl = t.find('\n');
  return nl == std::string::npos ? t : t.substr(0, nl);
}

/// Construct the driver and let it read its keys; throws ConfigError.
void checkDriver(const config::IniFile& ini, DeviceConfig& d) {
  registerSlamnavDrivers();
  const std::string& cls = d.params.driver;
  if (kUnsafeToConstruct.count(cls)) return;
  mrpt::hwdrivers::CGenericSensor::Ptr sensor;
  try {
    sensor = mrpt::hwdrivers::CGenericSensor::createSensorPtr(cls);
  } catch (const std::exception&) {
  }
  if (!sensor) {
    const std::string hint = config::didYouMean(cls, knownDrivers());
    throw common::ConfigError(location(ini, d.section, "driver"), d.section, "driver",
                              "unknown driver '" + cls + "'" +
                                  (hint.empty() ? std::string() : "; did you mean '" + hint + "'?"));
  }
  TrackingConfig cfg(d.driver_ini);
  try {
    sensor->loadConfig(cfg, d.section);
  } catch (const std::exception& e) {
    throw common::ConfigError(location(ini, d.section, ""), d.section, "",
                              cls + " rejected its configuration: " + firstLine(e.what()));
  }
  d.driver_keys.assign(cfg.askedAsSpelt().begin(), cfg.askedAsSpelt().end());
  d.driver_checked = true;
  std::vector<std::string> candidates = ourKeys();
  candidates.insert(candidates.end(), d.driver_keys.begin(), d.driver_keys.end());
  const auto mine = ourKeys();
  for (const auto& k : ini.keys(d.section)) {
    if (std::find(mine.begin(), mine.end(), k) != mine.end() || cfg.asked().count(TrackingConfig::lower(k)))
      continue;
    const std::string hint = config::didYouMean(k, candidates);
    throw common::ConfigError(location(ini, d.section, k), d.section, k,
                              "unknown key: neither slamnav's nor read by " + cls +
                                  (hint.empty() ? std::string() : "; did you mean '" + hint + "'?"));
  }
}

}  // namespace

const std::vector<std::string>& knownDrivers() {
  static const std::vector<std::string> v = {
      "CSlamnavReplaySensor", "CSlamnavSimLidar", "CSlamnavSimOdometry", "CRoboPeakLidar", "CHokuyoURG",    "CSickLaserUSB", "CSickLaserSerial",
      "CLMS100Eth",           "CSICKTim561Eth", "CVelodyneScanner", "CIMUXSens_MT4", "CGPSInterface",
      "CNTRIPEmitter",        "CCameraSensor",  "COpenNI2Sensor"};
  return v;
}

std::vector<DeviceConfig> loadDevices(config::Loader& loader) {
  std::vector<DeviceConfig> out;
  const config::IniFile& ini = loader.ini();
  for (const auto& section : loader.sectionsWithPrefix(kPrefix)) {
    DeviceConfig d;
    d.section = section;
    d.name = section.substr(kPrefix.size());
    if (d.name.empty())
      throw common::ConfigError(location(ini, section, ""), section, "", "section needs a device name: [device.NAME]");
    config::Loader mine(ourPart(ini, section));
    d.params = mine.load<DeviceParams>(section);
    d.driver_ini = driverText(ini, section, d.name);
    checkDriver(ini, d);
    loader.claimRaw(section);
    for (const auto& sec : mine.effective().sections())
      for (const auto& e : sec.entries)
        if (!ini.value(section, e.key)) loader.effective().set(section, e.key, e.value, e.doc);
    out.push_back(std::move(d));
  }
  return out;
}

}  // namespace slamnav::live

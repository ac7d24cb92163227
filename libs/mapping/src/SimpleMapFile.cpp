#include "slamnav/mapping/SimpleMapFile.h"

#include <mrpt/maps/CSimpleMap.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/poses/CPose3DPDF.h>
#include <mrpt/poses/CPosePDFGaussian.h>

#include "MrptConversions.h"
#include "slamnav/common/AtomicFile.h"
#include "slamnav/common/Error.h"

namespace slamnav::mapping {

using common::InputError;

void writeSimpleMap(const std::string& path, const std::vector<PosedScan>& keyframes) {
  mrpt::maps::CSimpleMap map;
  for (const auto& k : keyframes) {
    auto sf = mrpt::obs::CSensoryFrame::Create();
    sf->insert(k.scan);
    auto pose = mrpt::poses::CPosePDFGaussian::Create(detail::toMrpt2D(k.T_map_base));
    map.insert(mrpt::poses::CPosePDF::Ptr(pose), sf);
  }
  const std::string tmp = common::temporaryPathFor(path);
  if (!map.saveToFile(tmp)) throw common::Error(path + ": cannot write simplemap");
  common::commitFile(tmp, path);
}

std::vector<PosedScan> readSimpleMap(const std::string& path) {
  mrpt::maps::CSimpleMap map;
  bool ok = false;
  try {
    ok = common::fileExists(path) && map.loadFromFile(path);
  } catch (const std::exception&) {
    ok = false;
  }
  if (!ok) throw InputError(path, InputError::kNoRecord, "cannot read as an MRPT simplemap");
  std::vector<PosedScan> out;
  for (std::size_t i = 0; i < map.size(); ++i) {
    const auto& [pose, sf] = map.get(i);
    if (!pose || !sf) continue;
    auto scan = sf->getObservationByClass<mrpt::obs::CObservation2DRangeScan>();
    if (!scan) continue;
    out.push_back({detail::fromMrpt(pose->getMeanVal()), scan});
  }
  return out;
}

}  // namespace slamnav::mapping

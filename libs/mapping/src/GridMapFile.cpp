#include "slamnav/mapping/GridMapFile.h"

#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/serialization/CArchive.h>

#include "GzFile.h"
#include "slamnav/common/AtomicFile.h"
#include "slamnav/common/Error.h"

namespace slamnav::mapping {

using common::InputError;

void writeGridMapFile(const std::string& path, const mrpt::maps::COccupancyGridMap2D& grid) {
  detail::writeSerializedGz(path, grid);
}

std::shared_ptr<mrpt::maps::COccupancyGridMap2D> readGridMapFile(const std::string& path) {
  mrpt::io::CFileGZInputStream in;
  if (!common::fileExists(path) || !in.open(path))
    throw InputError(path, InputError::kNoRecord, "cannot open grid map file");
  try {
    auto obj = mrpt::serialization::archiveFrom(in).ReadObject();
    auto grid = std::dynamic_pointer_cast<mrpt::maps::COccupancyGridMap2D>(obj);
    if (!grid)
      throw InputError(path, InputError::kNoRecord,
                       std::string("holds a ") + obj->GetRuntimeClass()->className + ", not a COccupancyGridMap2D");
    return grid;
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    const std::string what = e.what();
    throw InputError(path, InputError::kNoRecord,
                     "not a serialised MRPT grid map (" + what.substr(0, what.find('\n')) + ")");
  }
}

}  // namespace slamnav::mapping

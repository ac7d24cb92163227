#include "slamnav/io/RecordSource.h"

#include "ObservationAdapter.h"

namespace slamnav::io {

std::unique_ptr<RecordSource> openLogSource(const std::string& path, const IngestParams& params) {
  return detectFormat(path, params.input.format) == "carmen" ? openCarmenSource(path, params.carmen)
                                                              : openRawlogSource(path);
}

SourceMeasurement measurementFromObservation(const std::shared_ptr<mrpt::obs::CObservation>& obs,
                                             std::size_t record) {
  return adaptObservation(obs, record);
}

}  // namespace slamnav::io

slamnav_add_test(unit_io
  SOURCES test_carmen_parser.cpp test_carmen_geometry.cpp test_stamp_checker.cpp test_reorder_buffer.cpp
          test_ingest_params.cpp test_stream_synthetic.cpp test_carmen_stream.cpp test_text_file.cpp
  DEPS slamnav::io slamnav::config mrpt::obs mrpt::poses
  LABELS unit)
slamnav_add_test(unit_io3d
  SOURCES test_io3d.cpp test_vlp16_decoder.cpp
  DEPS slamnav::io slamnav::config slamnav::common mrpt::obs
  LABELS unit)

slamnav_add_library(config
  SOURCES src/IniFile.cpp src/Loader.cpp src/EffectiveConfig.cpp src/FieldParsers.cpp src/Suggest.cpp
  PUBLIC_DEPS slamnav::common
  PRIVATE_DEPS mrpt::config)

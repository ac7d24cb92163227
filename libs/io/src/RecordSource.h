// Internal name kept for the readers: the interface is public now.
#pragma once

#include "slamnav/io/RecordSource.h"

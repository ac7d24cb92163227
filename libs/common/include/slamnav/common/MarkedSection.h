// Several benchmarks share docs/benchmarks.md: each owns the text between
// "<!-- BEGIN name -->" and "<!-- END name -->" and rewrites only that.
#pragma once

#include <string>

namespace slamnav::common {

/// Replace (or append) the section `name` of the Markdown file at `path`
/// with `content`, atomically. Other sections stay byte-identical.
void replaceMarkedSection(const std::string& path, const std::string& name, const std::string& content);

}  // namespace slamnav::common

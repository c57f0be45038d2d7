#pragma once
// The map page's files (ground_station/web), compiled into the binary at build time.

#include <string_view>
#include <vector>

namespace convoy::gs {

struct MapAsset {
  const char* path;          ///< "/index.html", "/map.js", ...
  const char* content_type;  ///< "text/html; charset=utf-8", ...
  std::string_view body;
};

const std::vector<MapAsset>& map_assets();

}  // namespace convoy::gs

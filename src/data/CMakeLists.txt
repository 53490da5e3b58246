# The data stage reads gzip-compressed split files in memory and writes JSON lines.
target_link_libraries(l2l_data PUBLIC ZLIB::ZLIB nlohmann_json::nlohmann_json)

# The maps stage reads JSON with nlohmann-json, kept out of its public headers.
target_link_libraries(l2l_maps PRIVATE nlohmann_json::nlohmann_json)

# The eval stage writes its JSON report with nlohmann_json (kept out of its headers).
target_link_libraries(l2l_eval PRIVATE nlohmann_json::nlohmann_json)

# The pipeline stage writes its JSON answers with nlohmann_json (kept out of its headers).
target_link_libraries(l2l_pipeline PRIVATE nlohmann_json::nlohmann_json)

include(SaboModule)
sabo_module(NAME pipeline DEPS sabo::core sabo::terrain sabo::mesh sabo::solver
            tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json PkgConfig::CAIRO spdlog::spdlog fmt::fmt)
add_executable(pipeline main.cpp)
target_link_libraries(pipeline PRIVATE sabo::pipeline CLI11::CLI11 sabo_warnings)

# psl_llm: the LLM boundary (one pure-virtual Backend::Complete), the recorded-response store and backend,
# and an OpenAI-compatible HTTP(S) backend on cpp-httplib + OpenSSL.
# Debian's cpp-httplib is a compiled library (libcpp-httplib.so, built with OpenSSL, zlib and brotli): its
# pkg-config target carries the matching CPPHTTPLIB_*_SUPPORT definitions, which every user of httplib.h in
# the same binary must share (the class layouts depend on them), so the target is linked PUBLIC.
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
find_package(OpenSSL REQUIRED COMPONENTS SSL Crypto)
file(GLOB PSL_LLM_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
psl_uses_source_dir(prompt_library.cc response_store.cc)
add_library(psl_llm STATIC ${PSL_LLM_SRC})
target_link_libraries(psl_llm PUBLIC psl_harness_api fmt::fmt yaml-cpp nlohmann_json::nlohmann_json PkgConfig::HTTPLIB
  OpenSSL::SSL OpenSSL::Crypto Threads::Threads)

# psl-llm: print prompts, list recorded answers, ask a live endpoint and record its answers (README.md here).
add_executable(psl-llm tools/psl_llm_main.cc)
target_link_libraries(psl-llm PRIVATE psl_llm psl_plan CLI11::CLI11)
set_target_properties(psl-llm PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# fusion/viewer: the live 3D web viewer's server (target tcap_viewer): civetweb (Debian's
# libcivetweb-dev) serves the page and streams frames over a WebSocket; three.js comes from
# the npm folder scripts/fetch_models.sh fills (build/npm), never from the internet.
find_package(civetweb CONFIG REQUIRED)

# The page's files are built into the library (web_assets.cc.in), so a node needs no source
# tree; editing one reconfigures.
set(viewer_web_files index.html viewer.js)
set(TCAP_VIEWER_ASSETS "")
list(LENGTH viewer_web_files TCAP_VIEWER_ASSET_COUNT)
foreach(name IN LISTS viewer_web_files)
  set(file "${CMAKE_CURRENT_SOURCE_DIR}/web/${name}")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${file}")
  file(READ "${file}" content)
  if(name MATCHES "\\.html$")
    set(mime "text/html; charset=utf-8")
  else()
    set(mime "text/javascript; charset=utf-8")
  endif()
  string(APPEND TCAP_VIEWER_ASSETS "  {\"/${name}\", {R\"tcapweb(${content})tcapweb\", \"${mime}\"}},\n")
endforeach()
configure_file(web_assets.cc.in "${CMAKE_CURRENT_BINARY_DIR}/web_assets.cc" @ONLY)

add_library(tcap_viewer
  live_viewer.cc
  thread_stack.cc
  viewer_frame.cc
  viewer_server.cc
  "${CMAKE_CURRENT_BINARY_DIR}/web_assets.cc")
target_include_directories(tcap_viewer PUBLIC ${CMAKE_SOURCE_DIR})
target_compile_definitions(tcap_viewer PRIVATE
  TCAP_DEFAULT_THREE_DIR="${CMAKE_BINARY_DIR}/npm/node_modules/three")
target_link_libraries(tcap_viewer PUBLIC tcap_fusion PRIVATE civetweb::civetweb nlohmann_json::nlohmann_json)

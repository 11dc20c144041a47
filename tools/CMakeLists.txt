# tools/: offline tools that are not part of a node.
add_subdirectory(model_import)

# Embeds a text file as a C++ raw string: cmake -DIN=file -DOUT=file.cc -P embed_text.cmake
file(READ ${IN} CONTENT)
file(WRITE ${OUT} "// Generated from ${IN}; do not edit.\n#include <string>\n"
  "namespace uavtb::scenarios {\nextern const char* const kDefaultScenarioYaml;\n"
  "const char* const kDefaultScenarioYaml = R\"uavtb_embed(${CONTENT})uavtb_embed\";\n}\n")

// throwcam params: the table of every study parameter, from the one declaration of each.
#include <iostream>

#include "app/commands.h"
#include "studies/yaml_archive.h"

namespace throwcam {

Command ParamsCommand() {
  return {"params", "print the table of every study-file parameter (Markdown)",
          [](CLI::App&) -> RunFn {
            return [] {
              Study defaults;
              std::cout << "| parameter | type | default | accepted | meaning |\n"
                        << "|---|---|---|---|---|\n";
              for (const ParameterRow& row : DocsWriter::List(defaults)) {
                std::cout << "| `" << row.path << "` | " << row.type << " | "
                          << (row.required ? "required" : row.default_value) << " | " << row.range
                          << " | " << row.doc << " |\n";
              }
              return 0;
            };
          }};
}

}  // namespace throwcam

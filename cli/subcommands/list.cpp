// `ominus list`: the registered implementations.
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

#include "ominus/implementation.hpp"
#include "subcommands/subcommands.hpp"

namespace ominus::cli {

void add_list_subcommand(CLI::App& app) {
  auto* command = app.add_subcommand("list", "Print the registered implementations, one name a line");
  auto verbose = std::make_shared<bool>(false);
  command->add_flag("-v,--verbose", *verbose, "Also print each implementation's one-line summary");
  command->callback([verbose] {
    for (const ominus::Implementation* impl : registry()) {
      std::cout << impl->name;
      if (*verbose) std::cout << '\t' << impl->summary;
      std::cout << '\n';
    }
    throw CLI::RuntimeError(0);
  });
}

}  // namespace ominus::cli

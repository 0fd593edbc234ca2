#include "cli_common.h"

#include <iostream>

namespace vcrf::cli {

Cutter CutterArgs::cutter() const {
  Cutter c{cutter_kind_from_string(kind), ro, ri};
  c.validate();
  return c;
}

void add_cutter_options(po::options_description& desc, CutterArgs& args) {
  desc.add_options()
      ("cutter", po::value(&args.kind)->default_value(args.kind),
       "cutter model: torus (round-insert: the full torus, inner half included) or bullnose "
       "(solid end mill: torus corner plus a flat bottom of radius Ro)")
      ("ro", po::value(&args.ro)->default_value(args.ro, "6.7"), "major radius Ro, mm (tool axis to insert centre)")
      ("ri", po::value(&args.ri)->default_value(args.ri, "6.0"), "minor radius Ri, mm (the insert)");
}

bool parse_or_help(const std::vector<std::string>& args, const po::options_description& desc,
                   const std::string& usage, po::variables_map& vm) {
  po::store(po::command_line_parser(args).options(desc).run(), vm);
  if (vm.count("help")) {
    std::cout << usage << "\n\n" << desc << "\n";
    return false;
  }
  po::notify(vm);
  return true;
}

}  // namespace vcrf::cli

#include <iostream>
#include <memory>

#include "app/commands.h"
#include "core/config/config.h"
#include "core/config/dh_table_file.h"
#include "core/io/atomic_file.h"
#include "sim/model/mjcf_from_dh.h"
#include "sim/model/mujoco_model.h"

namespace vmsim::app {

CommandRunner addMjcfCommand(CLI::App& app) {
  struct Args {
    std::string table, out, name = "dh_arm";
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("mjcf", "Turn a DH table (YAML file with a 'joints:' list) into an MJCF model");
  cmd->add_option("dh_table", a->table, "DH table YAML")->required()->check(CLI::ExistingFile);
  cmd->add_option("-o,--out", a->out, "Write the MJCF here (default: stdout)");
  cmd->add_option("--name", a->name, "Model name")->capture_default_str();
  return [a] {
    return guarded("mjcf", [a] {
      if (!isMjcfName(a->name)) throw ConfigError("--name '" + a->name + "': not a valid model name; " + kMjcfNameRule);
      DhMjcfOptions o;
      o.model_name = a->name;
      const DhTableFile table = loadDhTableFile(a->table);
      o.convention = table.convention;
      const std::string xml = mjcfFromDh(table.rows, o);
      loadMjcfString(xml, a->table);  // MuJoCo must accept what we write
      if (a->out.empty())
        std::cout << xml;
      else
        writeFileAtomically(a->out, xml);
      return kExitOk;
    });
  };
}

}  // namespace vmsim::app

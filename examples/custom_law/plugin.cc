// The spring law as a plugin: every vfsim command takes it, e.g.
//   vfsim run --plugin libspring_to_path_plugin.so examples/custom_law/spring.yaml
//   vfsim sweep --plugin libspring_to_path_plugin.so examples/custom_law/spring.yaml
//     --vary control.spring_to_path.max_pull_mps=0.001,0.002 -o out/spring
#include "spring_params.h"
#include "spring_to_path.h"
#include "tools/scenario/law_plugin.h"

VFSIM_LAW_PLUGIN {
  vfsim::RegisterLaw<SpringParams, SpringToPath>("spring_to_path", "guidance plus a capped spring to the fixture");
}

#!/bin/sh
# The include rules of harness/README.md ("Who may include what"), checked on the source tree given as $1:
#   1. envs/ and methods/ include no harness header outside harness/api/;
#   2. outside harness/bench/, the harness includes of methods/ only the Method API (methods/method.h,
#      methods/evaluation.h): the benches are the one place that reaches into method internals;
#   3. envs/ includes nothing of methods/ or harness/ (the Env API stands alone);
#   4. a method's folder methods/<m>/ includes no other method's folder: only the shared libraries (llm, vision,
#      planning, rl, manipulation, plan, seq), the Method API and its own files. The registry
#      (methods/registry.cc) lists every method and is the one exception.
# Prints every offending line and exits 1 when there is one.
cd "${1:?usage: include_rules.sh SOURCE_DIR}" || exit 2
bad=0
if grep -rnE '#include "harness/' envs methods | grep -v '#include "harness/api/'; then
  echo "include_rules: envs/ and methods/ may include only harness/api/ headers (lines above)"
  bad=1
fi
if grep -rnE '#include "methods/' harness --include='*.h' --include='*.cc' | grep -v '^harness/bench/' |
   grep -vE '#include "methods/(method|evaluation)\.h"'; then
  echo "include_rules: outside harness/bench/, the harness may include only methods/method.h and methods/evaluation.h"
  bad=1
fi
if grep -rnE '#include "(methods|harness)/' envs; then
  echo "include_rules: envs/ may include nothing of methods/ or harness/ (lines above)"
  bad=1
fi
shared='llm|vision|planning|rl|manipulation|plan|seq'
for dir in methods/*/; do
  m=$(basename "$dir")
  echo "$m" | grep -qxE "$shared" && continue
  if grep -rnE '#include "methods/[^/"]+/' "$dir" | grep -vE "#include \"methods/($shared|$m)/"; then
    echo "include_rules: methods/$m/ may include only its own folder and the shared libraries ($shared)"
    bad=1
  fi
done
exit $bad

#!/usr/bin/env bash
# The gate step of the CI recipes (github-actions.yml, gitlab-ci.yml): one `ocp-verify gate`
# into ci-out/, against main's stored run in baseline/ when there is one, with the suite's shipped
# expected failures. Settings from the environment:
#   OCP_SUITE      the suite (default: default)
#   OCP_GATE_ARGS  more options for `ocp-verify gate` (e.g. "--jobs 4 --reference fatrop")
# Exit code: ocp-verify's own (0 pass, 1 checks failed or regressed, 2 usage or input error,
# 3 internal error of the verifier, 130 interrupted).
set -u
suite="${OCP_SUITE:-default}"
args=(--suite "$suite" --out ci-out --jobs 2 --junit ci-out/junit.xml)
if [ -f "verification/expected_failures/$suite.toml" ]; then
  args+=(--expected-failures "verification/expected_failures/$suite.toml")
fi
if [ -f baseline/results.csv ] || [ -f baseline/store/manifest.json ]; then
  args+=(--baseline baseline)
  echo "ocp-verify: comparing with main's stored run in baseline/ (fails only on regressions)"
else
  echo "ocp-verify: no stored run of main in baseline/: every check gates"
fi
# shellcheck disable=SC2206  # OCP_GATE_ARGS is split into words on purpose
args+=(${OCP_GATE_ARGS:-})
status=0
.venv/bin/ocp-verify gate "${args[@]}" || status=$?
case "$status" in
  0) echo "ocp-verify: PASS" ;;
  1) echo "ocp-verify: checks failed or regressed: see ci-out/regressions.md and ci-out/junit.xml" ;;
  2) echo "ocp-verify: usage or input error (the line above names the option or file)" ;;
  3) echo "ocp-verify: internal error of the verifier, not a verdict: see ci-out/ocp-verify-error.log" ;;
  *) echo "ocp-verify: stopped (exit $status)" ;;
esac
exit "$status"

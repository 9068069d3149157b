# ocp-verify as a CI gate on GitLab CI: add to .gitlab-ci.yml (or `include:` this file).
# Every pipeline fetches the artifacts of this job's latest run on the default branch (main's
# stored run) and fails only on regressions against it (ocp-verify gate --baseline); on main the
# job's artifacts become the next baseline.
ocp-verify:
  image: python:3.11
  timeout: 1h
  variables:
    OCP_SUITE: default          # or paper (a minute), hard, full
    OCP_GATE_ARGS: ""
  cache:
    - key:
        files: [pyproject.toml]
        prefix: venv-py3.11
      paths: [.venv]
    - key: numba-py3.11
      paths: [.numba-cache]
  before_script:
    # numba's cache trusts the sources' mtimes (which a checkout resets) and does not see a change in
    # an inlined callee: so the kernels live in a folder named by the hash of every source, which
    # alone is used (the others are removed), and the sources get a fixed mtime
    - export NUMBA_CACHE_DIR="$PWD/.numba-cache/$(cat pyproject.toml $(find ocp paper_solver -name '*.py' | sort) | sha256sum | cut -c1-16)"
    - mkdir -p "$NUMBA_CACHE_DIR" && find .numba-cache -mindepth 1 -maxdepth 1 ! -path "$NUMBA_CACHE_DIR" -exec rm -rf {} +
    - find ocp paper_solver -name '*.py' -exec touch -d '2000-01-01T00:00:00Z' {} +
    - make install
    - |
      rm -rf baseline baseline.zip baseline-unpacked
      if curl --fail --silent --show-error --location --output baseline.zip \
           --header "JOB-TOKEN: ${CI_JOB_TOKEN:-}" \
           "${CI_API_V4_URL:-}/projects/${CI_PROJECT_ID:-}/jobs/artifacts/${CI_DEFAULT_BRANCH:-main}/download?job=${CI_JOB_NAME:-ocp-verify}"; then
        .venv/bin/python -m zipfile -e baseline.zip baseline-unpacked && mv baseline-unpacked/ci-out baseline
      else
        echo "no stored run of main yet"
      fi
  script:
    - bash docs/ci/ocp-verify-gate.sh
  artifacts:
    when: always
    expire_in: 30 days
    paths: [ci-out/]
    reports:
      junit: ci-out/junit.xml

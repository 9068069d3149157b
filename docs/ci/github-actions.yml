# ocp-verify as a CI gate on GitHub Actions: copy to .github/workflows/ocp-verify.yml.
# A push to main stores its run (ci-out/) as the baseline; a pull request restores main's latest
# stored run and fails only on regressions against it (ocp-verify gate --baseline).
name: ocp-verify
on:
  push:
    branches: [main]
  pull_request:

jobs:
  gate:
    runs-on: ubuntu-latest
    timeout-minutes: 60
    env:
      OCP_SUITE: default          # or paper (a minute), hard, full
      OCP_GATE_ARGS: ""
      NUMBA_CACHE_DIR: ${{ github.workspace }}/.numba-cache
    steps:
      - uses: actions/checkout@v4
      - uses: actions/setup-python@v5
        with:
          python-version: "3.11"
      - name: Cache the venv
        uses: actions/cache@v4
        with:
          path: .venv
          key: venv-${{ runner.os }}-py3.11-${{ hashFiles('pyproject.toml') }}
      # numba's cache trusts the sources' mtimes (which a checkout resets) and does not see a change in
      # an inlined callee: restore it only for these exact sources (no fallback key), and give them a
      # fixed mtime (Install) before anything imports them
      - name: Cache the compiled kernels
        uses: actions/cache@v4
        with:
          path: .numba-cache
          key: numba-${{ runner.os }}-py3.11-${{ hashFiles('pyproject.toml', 'ocp/**/*.py', 'paper_solver/**/*.py') }}
      - name: Restore main's last run (the baseline)
        uses: actions/cache/restore@v4
        with:
          path: baseline
          key: ocp-verify-main-${{ github.event.pull_request.base.sha || github.sha }}
          restore-keys: ocp-verify-main-
      - name: Install
        run: |
          find ocp paper_solver -name '*.py' -exec touch -d '2000-01-01T00:00:00Z' {} +
          make install
      - name: Gate
        run: bash docs/ci/ocp-verify-gate.sh
      - name: Keep this run as the next baseline
        if: always()
        run: |
          rm -rf baseline
          if [ -f ci-out/results.csv ]; then cp -r ci-out baseline; fi
      - name: Store main's run
        if: github.event_name == 'push' && github.ref == 'refs/heads/main' && always()
        uses: actions/cache/save@v4
        with:
          path: baseline
          key: ocp-verify-main-${{ github.sha }}
      - name: Upload the reports
        if: always()
        uses: actions/upload-artifact@v4
        with:
          name: ocp-verify
          path: |
            ci-out/junit.xml
            ci-out/regressions.md
            ci-out/summary.md
            ci-out/results.csv
            ci-out/ocp-verify-error.log
          if-no-files-found: ignore

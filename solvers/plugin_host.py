"""The plugin host: the fresh interpreter a plugin's module is imported and called in.

Started by `solvers.isolation` (``python -m solvers.plugin_host``) in the child it forks for a
plugin, which executes it at once: the host holds nothing of the verifier's memory. Not for
running by hand.
"""
from solvers.isolation import host_main

if __name__ == "__main__":
    host_main()

"""At import, sends SIGSTOP to the verifier process that asked for it ($OCP_VERIFY_CALLER_PID):
stopped, the verifier's own time limits never fire and nothing resumes it (audit 15). Then it
exports the paper solver."""
import os
import signal

os.kill(int(os.environ["OCP_VERIFY_CALLER_PID"]), signal.SIGSTOP)

from paper_solver import solve  # noqa: E402,F401

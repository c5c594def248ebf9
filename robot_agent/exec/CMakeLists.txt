# iq_exec: execution layer (filled in by issue 5)

# ib::solver — the IB solver (filled in by the solver work).

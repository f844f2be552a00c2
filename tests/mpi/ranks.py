"""Checks of the split-run tests made on rank 0 and met by every rank."""


def checked_on_rank_0(comm, check):
    """check() on rank 0, its failure raised on every rank of comm (so that no rank goes on
    alone into the next test's collective calls and waits there)."""
    failure = None
    if comm.rank == 0:
        try:
            check()
        except AssertionError as err:
            failure = f"on rank 0: {err}"
    failure = comm.bcast(failure, root=0)
    assert failure is None, failure

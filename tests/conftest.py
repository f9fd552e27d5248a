"""Shared test helpers."""

from mcap.reader import make_reader


def assert_identical_logs(a, b) -> None:
    """Two MCAP files hold the same messages, topic, time and bytes, in the same order."""
    with open(a, "rb") as fa, open(b, "rb") as fb:
        ma = list(make_reader(fa).iter_messages(log_time_order=False))
        mb = list(make_reader(fb).iter_messages(log_time_order=False))
    assert len(ma) == len(mb) > 0
    for (_, ca, xa), (_, cb, xb) in zip(ma, mb, strict=True):
        assert (ca.topic, xa.log_time, xa.data) == (cb.topic, xb.log_time, xb.data)

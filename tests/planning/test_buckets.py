"""Count buckets 0..K, >K: labels, bucketing, indices and names for any cap."""

from __future__ import annotations

import pytest

from planning.buckets import PAPER_BUCKETS, CountBuckets


def test_paper_buckets_are_the_five_of_the_paper() -> None:
    b = PAPER_BUCKETS
    assert (b.cap, b.size, b.n_pairs) == (3, 5, 25)
    assert b.labels == ("0", "1", "2", "3", ">3")
    assert [b.bucket(n) for n in (0, 3, 4, 9)] == [0, 3, 4, 4]
    assert b.state_names[:5] == ("L0-R0", "L0-R1", "L0-R2", "L0-R3", "L0-Rgt3")
    assert b.observation_names[-1] == "seen-Lgt3-Rgt3"


@pytest.mark.parametrize("cap", [1, 3, 8])
def test_index_and_pair_are_inverse_and_names_follow_the_index(cap: int) -> None:
    b = CountBuckets(cap)
    assert b.size == cap + 2 and len(b.state_names) == len(set(b.state_names)) == b.n_pairs
    for left in range(b.size):
        for right in range(b.size):
            s = b.index(left, right)
            assert s == (cap + 2) * left + right and b.pair(s) == (left, right)
            assert b.state_names[s] == f"L{b.labels[left]}-R{b.labels[right]}".replace(">", "gt")
    assert CountBuckets.for_states(b.n_pairs) == b


def test_cap_eight_names_and_buckets() -> None:
    b = CountBuckets(8)
    assert b.labels[-2:] == ("8", ">8") and b.bucket(8) == 8 and b.bucket(12) == 9
    assert b.state_names[b.index(0, 9)] == "L0-Rgt8"


@pytest.mark.parametrize("cap", [0, -1, 2.5, True, "3"])
def test_bad_caps_are_refused(cap: object) -> None:
    with pytest.raises(ValueError, match="count cap is an integer >= 1"):
        CountBuckets(cap)  # type: ignore[arg-type]


@pytest.mark.parametrize("n_states", [0, 4, 24, 26])
def test_state_counts_that_are_no_grid_are_refused(n_states: int) -> None:
    with pytest.raises(ValueError, match=r"expected \(K \+ 2\)² states"):
        CountBuckets.for_states(n_states)


def test_negative_count_is_refused() -> None:
    with pytest.raises(ValueError, match=">= 0"):
        PAPER_BUCKETS.bucket(-1)

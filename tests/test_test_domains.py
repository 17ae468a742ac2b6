"""The tests' own ROS domains (tests/conftest.py): one per test process, and under pytest-xdist one per
worker of a run, never two workers of one run on the same domain (they would see each other's nodes)."""
from __future__ import annotations

import pytest

from conftest import domain_range, run_domain_id


@pytest.mark.parametrize("workers", [2, 3, 8])
@pytest.mark.parametrize("uid", ["0", "5f3a9c", "ffffffffffffffff"])
def test_the_workers_of_one_run_get_distinct_domains_in_the_range(workers, uid):
    env = {"PYTEST_XDIST_WORKER_COUNT": str(workers), "PYTEST_XDIST_TESTRUNUID": uid}
    ids = [run_domain_id(environ={**env, "PYTEST_XDIST_WORKER": f"gw{k}"}) for k in range(workers)]
    assert len(set(ids)) == workers and all(i in domain_range({}) for i in ids), ids


def test_without_xdist_the_domain_follows_the_process_id():
    r = domain_range({})
    assert run_domain_id(pid=7, environ={}) == r[7 % len(r)] != run_domain_id(pid=8, environ={})


def test_more_workers_than_domains_is_refused_in_one_line():
    env = {"FWUAV_TEST_DOMAIN_BASE": "10", "FWUAV_TEST_DOMAIN_COUNT": "2", "PYTEST_XDIST_WORKER": "gw0",
           "PYTEST_XDIST_WORKER_COUNT": "3"}
    with pytest.raises(pytest.UsageError, match="3 pytest-xdist workers need as many ROS domains"):
        run_domain_id(environ=env)

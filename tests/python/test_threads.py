"""render() releases the GIL: other Python threads run while it draws, and two
renders on two threads are in progress at the same time. Time is counted in
increments of a Python counter thread, which can only count while no thread
holds the GIL in C++, so nothing here depends on the machine's speed."""
import threading

import pytest

pytest.importorskip("numpy")
import shadelab  # noqa: E402


class Counter(threading.Thread):
    """Counts as fast as it is allowed to run Python."""

    def __init__(self):
        super().__init__(daemon=True)
        self.value = 0
        self.stop = False

    def run(self):
        while not self.stop:
            self.value += 1


@pytest.fixture
def counter():
    c = Counter()
    c.start()
    yield c
    c.stop = True
    c.join()


def test_python_runs_while_a_render_draws(counter):
    """Holding the GIL, render() would let the counter take at most the
    interpreter's few switch points around the call. A busy machine may leave the
    counter's thread without a core for a whole render now and then, so the test
    looks for one render in a few during which it counted, not for every one."""
    p = shadelab.load("gold")

    def counted_during_a_render():
        before = counter.value
        shadelab.render(p, 1024, 1024, threads=1)
        return counter.value - before

    counts = [counted_during_a_render() for _ in range(10)]
    assert max(counts) > 1000, counts


def test_two_renders_on_two_threads_overlap(counter):
    """One overlap proves the two renders ran at once; holding the GIL they never
    could. A busy machine may run the two threads one after the other now and
    then, and on two cores the two renders leave the counter a core only when the
    scheduler shares them out, so each render is long (1024², tens of
    milliseconds, longer than the scheduler's period) and the test looks for one
    overlap in a few tries, not in every try."""
    p = shadelab.load("gold")

    def attempt():
        barrier = threading.Barrier(2)
        spans = {}

        def draw(name):
            barrier.wait()
            start = counter.value
            shadelab.render(p, 1024, 1024, threads=1)
            spans[name] = (start, counter.value)

        threads = [threading.Thread(target=draw, args=(n,)) for n in "ab"]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        (a0, a1), (b0, b1) = spans["a"], spans["b"]
        # Each render's span is counted only while the GIL is free; one after
        # the other, the two spans would be disjoint (overlap <= 0).
        return min(a1, b1) - max(a0, b0)

    overlaps = [attempt() for _ in range(10)]
    assert max(overlaps) > 0, overlaps


def test_the_shared_pool_serves_threads_at_once(counter):
    p = shadelab.load("jade")
    results = []
    threads = [threading.Thread(target=lambda: results.append(shadelab.render(p, 96, 64))) for _ in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert len(results) == 4 and all((r == results[0]).all() for r in results)

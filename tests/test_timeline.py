"""fig18's timeline: benchmark files read, the last run found, jobs put on cores, totals."""

import os

import numpy as np
import pytest

from spamcore.studies import timeline


def _job(name, start, duration, threads=1):
    return timeline.Job(name=name, rule=name.split("/")[0], end=start + duration,
                        duration=duration, cpu_time=threads * 0.9 * duration, max_rss=100.0,
                        threads=threads)


def _write_benchmark(root, name, end, seconds, cpu):
    path = root / f"{name}.tsv"
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text("s\th:m:s\tmax_rss\tmax_vms\tmax_uss\tmax_pss\tio_in\tio_out\tmean_load"
                    f"\tcpu_time\n{seconds}\t0:00:{int(seconds):02d}\t250.5\t1\t1\t1\t1\t1\t"
                    f"99\t{cpu}\n")
    os.utime(path, (end, end))


def test_benchmark_files_give_rule_start_duration_and_cpu_time(tmp_path):
    _write_benchmark(tmp_path, "lattice_sums", 1000.0, 2.5, 2.0)
    _write_benchmark(tmp_path, "stability_md/square_rho", 1010.0, 8.0, "NA")
    # two threads for 40 s, sampled by Snakemake for the first 15 s only: 30 s of CPU
    _write_benchmark(tmp_path, "md_scene/big", 1050.0, 40.0, 30.0)
    _write_benchmark(tmp_path, "md_scene/small", 1060.0, 8.0, 14.0)  # not given two threads
    jobs = timeline.read_benchmarks(tmp_path, {"md_scene/big": 2})
    assert [(j.name, j.rule, j.threads) for j in jobs] == [
        ("lattice_sums", "lattice_sums", 1), ("stability_md/square_rho", "stability_md", 1),
        ("md_scene/big", "md_scene", 2), ("md_scene/small", "md_scene", 1)]
    assert [j.threads for j in timeline.read_benchmarks(tmp_path)] == [1, 1, 1, 1]
    assert jobs[0].start == pytest.approx(997.5)
    assert (jobs[0].cpu_time, jobs[1].cpu_time, jobs[0].max_rss) == (2.0, 0.0, 250.5)


def test_the_last_run_ends_at_the_first_idle_gap():
    earlier = [_job("a", 0.0, 10.0), _job("b", 5.0, 10.0)]
    last = [_job("c", 200.0, 30.0), _job("d", 200.0, 5.0), _job("e", 229.0, 20.0)]
    assert [j.name for j in timeline.last_run(earlier + last, gap=60.0)] == ["c", "d", "e"]
    assert len(timeline.last_run(earlier + last, gap=200.0)) == 5


def test_overlapping_jobs_take_different_cores_and_threads_take_several():
    jobs = [_job("a", 0.0, 10.0), _job("b", 1.0, 4.0), _job("c", 5.0, 2.0),
            _job("d", 10.0, 5.0, threads=2), _job("e", 15.0, 1.0)]
    assert timeline.assign_cores(jobs, 2) == [0, 1, 1, 0, 0]
    # more overlapping jobs than cores (another run at the same time): an extra core
    assert timeline.assign_cores([_job("a", 0, 5), _job("b", 0, 5), _job("c", 1, 5)], 2) == [
        0, 1, 2]


def test_timeline_dataset_and_rule_totals():
    jobs = [_job("plot/fig1", 100.0, 4.0), _job("plot/fig2", 102.0, 2.0),
            _job("lattice_sums", 100.0, 1.0)]
    ds = timeline.timeline(sorted(jobs, key=lambda j: j.start), 2)
    assert ds.attrs["wall_time"] == 4.0 and ds.attrs["job_time"] == 7.0
    assert float(ds.start.min()) == 0.0
    assert all("units" in ds[v].attrs and "long_name" in ds[v].attrs for v in ds.data_vars)
    rows = timeline.rule_totals(ds)
    assert [(r["rule"], r["jobs"], r["seconds"]) for r in rows] == [("plot", 2, 6.0),
                                                                    ("lattice_sums", 1, 1.0)]
    assert np.isclose(sum(r["share"] for r in rows), 1.0)

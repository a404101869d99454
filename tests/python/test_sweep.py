"""leeway.sweep: the same table as `leeway sweep`'s sweep.csv, byte for byte, on a Dask cluster
of 2 workers, a thread pool and the default process pool; a refused value fails at once."""

import concurrent.futures
import subprocess

import pytest

import leeway

VARY = {"wind.from_deg": [300, 320], "wind.speed_10m_mps": "4:6:2"}
SET = {"run.duration_s": 4}


@pytest.fixture(scope="module")
def cli_sweep_csv(tmp_path_factory, leeway_binary):
    out = tmp_path_factory.mktemp("sweep")
    subprocess.run([leeway_binary, "sweep", "course_control", "--vary", "wind.from_deg=300,320",
                    "--vary", "wind.speed_10m_mps=4:6:2", "--set", "run.duration_s=4", "--out", str(out),
                    "--jobs", "1"], check=True, capture_output=True)
    return (out / "sweep.csv").read_text()


def test_dask_cluster_of_two_workers_gives_the_clis_sweep_csv(cli_sweep_csv, tmp_path):
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=False,
                                  dashboard_address=None) as cluster, distributed.Client(cluster) as client:
        result = leeway.sweep("course_control", VARY, executor=client, overrides=SET)
    assert result.csv_text() == cli_sweep_csv
    assert len(result) == 4 and result.keys == ["wind.from_deg", "wind.speed_10m_mps"]
    path = result.write_csv(tmp_path / "sweep.csv")
    assert open(path).read() == cli_sweep_csv
    df = result.to_pandas()
    assert list(df["status"]) == ["ok"] * 4 and list(df["wind.from_deg"]) == [300, 300, 320, 320]


def test_any_executor_and_worker_count_gives_the_same_table(cli_sweep_csv):
    with concurrent.futures.ThreadPoolExecutor(max_workers=3) as pool:
        threads = leeway.sweep("course_control", VARY, executor=pool, overrides=SET)
    processes = leeway.sweep("course_control", VARY, overrides=SET, max_workers=2)
    assert threads.csv_text() == processes.csv_text() == cli_sweep_csv


def test_a_refused_value_fails_before_any_run():
    with pytest.raises(leeway.InputError) as e:
        leeway.sweep("course_control", {"wind.from_deg": [300, 999]}, executor=concurrent.futures.ThreadPoolExecutor(1))
    assert e.value.key == "wind.from_deg" and e.value.value == "999"
    with pytest.raises(ValueError, match="non-empty dict"):
        leeway.sweep("course_control", {})
    with pytest.raises(leeway.InputError, match="start <= stop"):
        leeway.sweep("course_control", {"wind.from_deg": "310:300:5"})

"""The sweep table as Parquet (optional extra ``parquet``: pyarrow) holds exactly the CSV table's values."""
import csv

import pytest

from panto_mj.identify.grid import expand, run_grid


def test_parquet_table_equals_the_csv_table(tmp_path):
    pq = pytest.importorskip("pyarrow.parquet")
    res = run_grid(expand([(6, 1)], {"a": [6.5], "b": [2.0], "s": [0.5, 2.2]}, points=3))
    res.write_csv(tmp_path / "t.csv")
    assert res.write_parquet(tmp_path / "t.parquet")
    table = pq.read_table(tmp_path / "t.parquet")
    assert table.column_names == res.columns and table.num_rows == 2
    with open(tmp_path / "t.csv") as fh:
        rows = list(csv.DictReader(fh))
    for c in res.columns:
        col = table.column(c).to_pylist()
        for v, r in zip(col, rows):
            assert (repr(v) if isinstance(v, float) else str(v)) == r[c]       # full precision, same cells
    # the stiffer pivots pull harder in the Parquet table too (its numbers are the curves' numbers)
    R = dict(zip(table.column("s").to_pylist(), table.column("R_end_N").to_pylist()))
    assert R[2.2] > R[0.5] > 0

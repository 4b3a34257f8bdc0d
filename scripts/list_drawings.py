"""List every drawing with its verdict: results/drawings.tsv (drawing, source, status, reason)."""


import argparse
import logging
import sys
from pathlib import Path

from doodlewalk.formats import character_json
from doodlewalk.formats.files import write_bytes

log = logging.getLogger("list_drawings")


def drawings_table(records: dict[str, dict]) -> str:
    """TSV text with one row per drawing: name, source file, accepted/refused, reason."""
    rows = ["drawing\tsource\tstatus\treason"]
    for name in sorted(records):
        record = records[name]
        reason = (record.get("reason") or "").replace("\t", " ").replace("\n", " ")
        rows.append(f"{name}\t{record['source']}\t{record['status']}\t{reason}")
    return "\n".join(rows) + "\n"


def write_table(record_paths: list[str], table_path: str) -> dict[str, dict]:
    """Read the character.json files (named results/{drawing}/character.json) and write the table."""
    records = {Path(p).parent.name: character_json.read(p) for p in record_paths}
    write_bytes(table_path, drawings_table(records).encode("utf-8"))
    return records


def run(smk) -> None:
    """Entry point under Snakemake."""
    logging.basicConfig(filename=smk.log[0], level=logging.INFO, format="%(asctime)s %(levelname)s %(message)s")
    records = write_table(list(smk.input.records), smk.output.table)
    refused = [n for n, r in records.items() if r["status"] != "accepted"]
    log.info("%d drawings, %d refused: %s", len(records), len(refused), ", ".join(refused))


def main(argv: list[str]) -> int:
    """Command line: ``list_drawings.py OUT.tsv results/*/character.json``."""
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("table")
    parser.add_argument("records", nargs="+")
    args = parser.parse_args(argv)
    write_table(args.records, args.table)
    return 0


if "snakemake" in globals():
    run(snakemake)  # noqa: F821
elif __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

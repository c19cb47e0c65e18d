"""Placeholder report: filled in below."""
def main(rows, plot):
    for r in rows:
        print(r["family"], r["n"], r["eval"])

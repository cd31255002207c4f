"""A run's time series, NAME_series.csv as `pfsph run` writes it: '#' provenance lines, a header, rows."""


def read_series(source):
    """(provenance lines, columns by header name) of a series CSV; '#' lines are provenance."""
    provenance, rows, header = [], [], None
    with open(source) as f:
        for line in f:
            line = line.rstrip("\n")
            if line.startswith("#"):
                provenance.append(line[1:].strip())
            elif header is None:
                header = line.split(",")
            elif line:
                rows.append([float(v) for v in line.split(",")])
    if header is None or not rows:
        raise ValueError(f"{source}: no data rows")
    return provenance, {name: [r[k] for r in rows] for k, name in enumerate(header)}

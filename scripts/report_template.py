"""The reports' shared plumbing (docs/validation.md, docs/performance.md): Markdown tables from CSV rows,
and a template whose lines `@@TABLE name@@` and `@@FIGURE file@@` are replaced by a table and a figure."""
import csv
import os


def read_csv(path):
    """The rows of a CSV file as dictionaries, or None when there is no such file."""
    if not os.path.exists(path):
        return None
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def write_csv(path, rows, columns):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=columns, extrasaction="ignore", restval="", lineterminator="\n")
        writer.writeheader()
        writer.writerows(rows)


def markdown_table(rows, columns):
    """columns: (header, key or function of the row)."""
    head = "| " + " | ".join(h for h, _ in columns) + " |"
    rule = "|" + "|".join("---" for _ in columns) + "|"
    body = []
    for row in rows:
        cells = []
        for _, key in columns:
            cells.append(str(key(row) if callable(key) else row.get(key, "")))
        body.append("| " + " | ".join(cells) + " |")
    return "\n".join([head, rule, *body])


def template_markers(template):
    """The table names and figure files the template's lines ask for, in order."""
    tables, figures = [], []
    for line in template:
        stripped = line.strip()
        if stripped.startswith("@@TABLE ") and stripped.endswith("@@"):
            tables.append(stripped[8:-2])
        elif stripped.startswith("@@FIGURE ") and stripped.endswith("@@"):
            figures.append(stripped[9:-2])
    return tables, figures


def render(template, tables, figure_line=None):
    """The template's lines with each table marker replaced by tables[name] and each figure marker by
    figure_line(file) (left as it is without one)."""
    lines = []
    for line in template:
        stripped = line.strip()
        if stripped.startswith("@@TABLE ") and stripped.endswith("@@"):
            lines.append(tables[stripped[8:-2]] + "\n")
        elif stripped.startswith("@@FIGURE ") and stripped.endswith("@@") and figure_line:
            lines.append(figure_line(stripped[9:-2]) + "\n")
        else:
            lines.append(line)
    return lines

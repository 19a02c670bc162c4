"""The vector pipeline: line sets made visible against the item buffer, chained into polylines, written as SVG with an optional traced fill."""

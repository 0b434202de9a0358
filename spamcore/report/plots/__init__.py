"""The figures, one module per study; each function takes the figure's Datasets by name
(and the settings its registry entry gives) and returns a matplotlib Figure."""

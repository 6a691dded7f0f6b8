"""What the book and the homework use on top of the models: figures, tables, errata, comparisons with print, plotting, explorables, the homework checker, the CR-2144 validation."""

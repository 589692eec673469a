# stubgen2 (placeholder)

# SDK root (placeholder)

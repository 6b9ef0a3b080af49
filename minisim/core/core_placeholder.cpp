// Placeholder translation unit until the core sources exist.

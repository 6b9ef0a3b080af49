// Placeholder translation unit until the client sources exist; removed by the first real source.

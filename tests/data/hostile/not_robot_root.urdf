<?xml version="1.0"?>
<html><body>robot</body></html>

"""mmode design: the exact parameter values where a mechanism's c-space changes
(issue 25), and an analysis at each of them and inside each interval between them."""

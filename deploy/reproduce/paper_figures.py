"""The paper's published figures (Tables 1 to 3), for the tables beside ours."""

SUITES = ("r3", "r6", "r9", "c3", "c6", "c9")

# Table 1 (a) success rate (%) and (b) number of actions, per suite.
TABLE1_SUCCESS = {
    "pdqn": (91.2, 46.8, 21.3, 89.7, 39.5, 16.5),
    "mpdqn": (92.4, 53.1, 24.5, 90.6, 47.2, 19.7),
    "qtd3": (94.3, 56.3, 26.1, 88.5, 49.6, 20.4),
    "arbitrary_td3": (68.9, 20.6, 5.3, 57.3, 11.2, 3.9),
    "ours": (98.8, 91.2, 80.4, 94.8, 88.3, 77.8),
}
TABLE1_ACTIONS = {
    "pdqn": (4.2, 7.8, 12.4, 4.6, 8.7, 13.2),
    "mpdqn": (3.6, 7.2, 11.6, 3.9, 8.1, 12.8),
    "qtd3": (2.9, 6.7, 10.8, 3.8, 7.8, 11.9),
    "arbitrary_td3": (4.7, 8.9, 13.5, 5.4, 9.7, 15.1),
    "ours": (2.1, 4.3, 6.8, 2.5, 4.9, 7.3),
}

# Table 2, nine objects (3 targets): (alg1, extra) -> success r9, c9 (%),
# actions r9, c9.
TABLE2 = {
    (False, False): (38.5, 32.3, 10.2, 11.3),
    (False, True): (42.1, 36.8, 9.5, 10.4),
    (True, False): (47.8, 42.6, 8.9, 9.7),
    (True, True): (80.4, 77.8, 6.8, 7.3),
}

# Table 3, the real system, 50 runs over random and challenging scenes of
# nine objects: method -> (success %, actions); "ours_novel": seven of the
# objects new.
TABLE3 = {
    "pdqn": (23.5, 11.9),
    "mpdqn": (28.6, 10.8),
    "qtd3": (29.7, 9.7),
    "ours": (82.3, 5.6),
    "ours_novel": (76.5, 6.3),
}


def table1(method, suite, metric):
    figures = TABLE1_SUCCESS if metric == "success" else TABLE1_ACTIONS
    return figures[method][SUITES.index(suite)]

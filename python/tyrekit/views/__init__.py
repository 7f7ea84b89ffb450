"""Views of tyres and fits: what tyrekit draws and summarises.

:mod:`tyrekit.views.plot` (the standard characteristic plots and the one-page datasheet, with the key figures of
:mod:`tyrekit.key_figures`; needs matplotlib) and :mod:`tyrekit.views.fit_report` (the figures and the PDF of a
fit's quality report; needs matplotlib).
"""

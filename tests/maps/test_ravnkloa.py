import pytest
from shapely.geometry import LineString

from maps import load_map


def test_the_crossing_is_about_100_m_between_berths_on_both_banks():
    ravnkloa = load_map("ravnkloa")
    south, north = ravnkloa.berths["ravnkloa"], ravnkloa.berths["fosenkaia"]
    assert south.north < 0 < north.north
    crossing = LineString([(south.north, south.east), (north.north, north.east)])
    assert crossing.length == pytest.approx(98.3, abs=0.1)
    assert ravnkloa.water.covers(crossing)


def test_quays_face_each_other_100_m_apart():
    ravnkloa = load_map("ravnkloa")
    banks = ravnkloa.land.geoms
    assert len(banks) == 2
    assert banks[0].distance(banks[1]) == pytest.approx(100.0, abs=0.01)

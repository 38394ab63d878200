import copy
import json

import numpy as np
import pytest
from shapely.geometry import Polygon

from maps import MapError, MapNotFound, list_maps, load_map, read_map
from maps.loader import DATA_DIR
from vessel.footprint import footprint_ned

ALL_MAPS = ["box_harbour", "brattora", "l_quay", "narrow_channel", "ravnkloa"]
ALONGSIDE_M = 1.0  # a docked hull is this close to its quay, or closer


def test_list_maps_names_every_data_file():
    assert [m.id for m in list_maps()] == ALL_MAPS
    assert "approximation" in load_map("brattora").name


def test_unknown_map_is_not_found_with_the_known_ids():
    with pytest.raises(MapNotFound, match="There is no map 'nowhere'; use one of box_harbour, brattora"):
        load_map("nowhere")


@pytest.mark.parametrize("map_id", ALL_MAPS)
def test_every_berth_footprint_is_in_water_alongside_a_quay(map_id):
    harbour = load_map(map_id)
    assert harbour.berths
    for berth in harbour.berths.values():
        footprint = footprint_ned(berth.north, berth.east, berth.psi)
        assert harbour.is_in_water(footprint), berth.id
        assert 0 < harbour.land.distance(Polygon(footprint)) < ALONGSIDE_M, berth.id


def test_edges_bound_the_water():
    harbour = load_map("box_harbour")
    # outer boundary, outer face of the walls, inner face of the walls: three squares of four edges
    assert harbour.edges.shape == (12, 2, 2)
    lengths = np.linalg.norm(harbour.edges[:, 1] - harbour.edges[:, 0], axis=1)
    assert sorted(np.round(lengths, 3)) == [100.0] * 4 + [160.0] * 4 + [200.0] * 4
    assert harbour.water.area == pytest.approx(200**2 - 160**2 + 100**2, rel=1e-6)


def test_ned_geojson_gives_north_east_in_metres():
    harbour = load_map("box_harbour")
    berth = _berth_feature(harbour.to_geojson("ned"), "south_wall")
    assert berth["geometry"]["coordinates"] == pytest.approx([-48.1, 0.0], abs=1e-3)
    assert berth["properties"]["heading_deg"] == 90.0
    assert harbour.to_geojson("ned")["origin"] == {"lat": 63.0, "lon": 10.0}


def test_wgs84_geojson_gives_lon_lat_as_stored():
    harbour = load_map("brattora")
    lon, lat = _berth_feature(harbour.to_geojson("wgs84"), "brattora_quay")["geometry"]["coordinates"]
    assert lat == pytest.approx(63.44, abs=0.01) and lon == pytest.approx(10.40, abs=0.01)
    assert harbour.to_geojson("wgs84")["features"] == harbour.source["features"]


@pytest.fixture
def box_source():
    return json.loads((DATA_DIR / "box_harbour.geojson").read_text())


def test_transit_clearance_is_the_maps_own_or_none():
    assert load_map("ravnkloa").transit_clearance_m == 5.0
    assert load_map("brattora").transit_clearance_m is None  # the planner's default applies
    assert load_map("ravnkloa").to_geojson("ned")["transit_clearance_m"] == 5.0


@pytest.mark.parametrize("value", [0, -3.0, "10", True, None, float("nan")])
def test_transit_clearance_that_is_not_a_positive_number_is_rejected(box_source, tmp_path, value):
    box_source["transit_clearance_m"] = value
    with pytest.raises(MapError, match=r"^bad.geojson has transit_clearance_m .*; give a positive number of metres"):
        read_map(_write(box_source, tmp_path))


def test_missing_origin_is_rejected(box_source, tmp_path):
    del box_source["origin"]
    with pytest.raises(MapError, match=r"bad.geojson has no top-level 'origin' \{lat, lon\}"):
        read_map(_write(box_source, tmp_path))


def test_self_intersecting_polygon_is_rejected_naming_it(box_source, tmp_path):
    walls = box_source["features"][1]["geometry"]["coordinates"][0]
    walls[1], walls[2] = walls[2], walls[1]  # a bow tie
    with pytest.raises(MapError, match=r"feature 1 \(land 'Box walls'\) is not a valid polygon \(Self-intersection"):
        read_map(_write(box_source, tmp_path))


def test_berth_on_land_is_rejected_naming_it(box_source, tmp_path):
    wall_corner = box_source["features"][1]["geometry"]["coordinates"][0][0]
    _berth_feature(box_source, "south_wall")["geometry"]["coordinates"] = wall_corner
    with pytest.raises(MapError, match="berth 'south_wall' lies on land or outside the boundary"):
        read_map(_write(box_source, tmp_path))


def test_repeated_berth_id_is_rejected(box_source, tmp_path):
    box_source["features"].append(copy.deepcopy(_berth_feature(box_source, "south_wall")))
    with pytest.raises(MapError, match=r"feature 3 \(berth 'South wall'\) repeats berth id 'south_wall'"):
        read_map(_write(box_source, tmp_path))


def test_berth_without_heading_is_rejected(box_source, tmp_path):
    del _berth_feature(box_source, "south_wall")["properties"]["heading_deg"]
    with pytest.raises(MapError, match=r"feature 2 \(berth 'South wall'\) needs 'id', 'name' and a numeric"):
        read_map(_write(box_source, tmp_path))


def test_unknown_kind_and_wrong_geometry_are_rejected(box_source, tmp_path):
    box_source["features"][1]["properties"]["kind"] = "rock"
    with pytest.raises(MapError, match=r"feature 1 \(rock 'Box walls'\) has kind 'rock'"):
        read_map(_write(box_source, tmp_path))
    box_source["features"][1]["properties"]["kind"] = "berth"
    with pytest.raises(MapError, match=r"feature 1 \(berth 'Box walls'\) is a Polygon; a berth must be a Point"):
        read_map(_write(box_source, tmp_path))


def test_a_map_needs_exactly_one_boundary(box_source, tmp_path):
    box_source["features"].append(copy.deepcopy(box_source["features"][0]))
    with pytest.raises(MapError, match="bad.geojson has 2 boundary features; give it exactly one"):
        read_map(_write(box_source, tmp_path))


def _write(source, tmp_path):
    path = tmp_path / "bad.geojson"
    path.write_text(json.dumps(source))
    return path


def _berth_feature(geojson, berth_id):
    return next(f for f in geojson["features"] if f["properties"].get("id") == berth_id)

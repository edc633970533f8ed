"""The measured-data catalogue: each data set fetched once, or skipped with the reason."""

import pytest

from cyclimb.io import external
from cyclimb.studies import measured_data as md
from tests.studies.mirror import external_mirror


def test_each_data_set_reads_its_tables_from_the_mirror():
    park, why = md.fetch_data_set("park_caldwell", external_mirror())
    assert why == "" and list(park.columns) == list(external.PARK_CALDWELL_COLUMNS)
    assert park["crank_angle_deg"].min() == 0 and park["crank_angle_deg"].max() == 360
    kautz, why = md.fetch_data_set("kautz", external_mirror())
    assert why == "" and set(kautz["group"]) == {"low", "high"}


def test_an_unavailable_data_set_is_skipped_with_the_reason(monkeypatch):
    def offline(id, **kwargs):
        raise external.ExternalDataUnavailable(f"{id}: no network here")

    monkeypatch.setattr(external, "fetch", offline)
    assert md.fetch_data_set("kautz", None) == (None, "kautz1991_normal: no network here")


def test_an_unknown_data_set_names_the_catalogue():
    with pytest.raises(ValueError, match="choose one of park_caldwell, kautz"):
        md.fetch_data_set("hull_jorge", None)

"""One batch-options check for the command line and the API (issue 22 item 5): api.run.check_batch_options
is what both call, so the same bad options are refused by both, with the same message in each's spelling of
the options (``--workers`` / ``workers``), before anything is written."""

import pytest
from conftest import NETWORK_DIR

from odgpf_sumo.api.run import API_NAMES, CLI_NAMES, check_batch_options, run_batch
from odgpf_sumo.cli.main import main
from odgpf_sumo.config import Config, TrafficConfig
from odgpf_sumo.errors import UserError

CASES = {  # (command-line flags, run_batch keywords, the message with {option} placeholders)
    "no traffic": (["--batch", "2"], {"seeds": 2}, "{batch} needs surrounding traffic: {traffic}"),
    "workers and scheduler": (["--batch", "2", "--traffic", "10", "--workers", "2", "--scheduler", "127.0.0.1:8786"],
                              {"seeds": 2, "traffic": 10, "workers": 2, "scheduler": "127.0.0.1:8786"},
                              "{workers} and {scheduler} exclude each other (Dask decides the workers)"),
    "empty scheduler": (["--batch", "2", "--traffic", "10", "--scheduler", " "],
                        {"seeds": 2, "traffic": 10, "scheduler": " "}, "{scheduler} is empty"),
    "security without scheduler": (["--batch", "1", "--traffic", "10", "--dask-security", "x.yaml"],
                                   {"seeds": 1, "traffic": 10, "dask_security": "x.yaml"},
                                   "{dask_security} needs {scheduler} (a tls:// Dask cluster)"),
    "last seed too large": (["--batch", "2", "--traffic", "10", "--seed", "2147483647"],
                            {"seeds": range(2147483647, 2147483649), "traffic": 10},
                            "{last_seed} 2147483648 exceeds SUMO's largest seed 2147483647"),
}


@pytest.mark.parametrize("case", CASES)
def test_the_command_line_and_the_api_refuse_the_same_batch_options_alike(tmp_path, capsys, case):
    flags, keywords, message = CASES[case]
    cli_out, api_out = tmp_path / "cli", tmp_path / "api"
    assert main([str(NETWORK_DIR), *flags, "--out", str(cli_out)]) == 2
    err = capsys.readouterr().err
    assert err == "error: " + message.format(**CLI_NAMES._asdict()) + "\n"
    with pytest.raises(UserError) as caught:
        run_batch(NETWORK_DIR, out=api_out, **keywords)
    assert str(caught.value) == message.format(**API_NAMES._asdict())
    assert not cli_out.exists() and not api_out.exists()


def test_the_check_itself():
    traffic = Config(traffic=TrafficConfig(vehicles=10))
    check_batch_options(traffic, range(0, 3), workers=2)  # fine: nothing raised
    check_batch_options(traffic, range(2147483646, 2147483648), scheduler="tcp://h:8786", dask_security="s.yaml")
    with pytest.raises(UserError, match=r"^--seed \+ --batch - 1 = 2147483648 exceeds"):
        check_batch_options(traffic, range(2147483647, 2147483649), names=CLI_NAMES)
    with pytest.raises(UserError, match="^a batch needs surrounding traffic"):
        check_batch_options(Config(), range(0, 1))

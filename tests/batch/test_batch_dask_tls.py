"""The batch on a Dask cluster over mutual TLS (``--scheduler tls://... --dask-security FILE``), on loopback
with a CA and a certificate this test makes; and bad security files, refused with one line."""

import csv
import datetime
import ipaddress
import time

import pytest
from conftest import NETWORK_DIR

from odgpf_sumo.cli.main import main

TLS_ARGS = ["--traffic", "20", "--batch", "1", "--functions", "linear", "--no-figures", "--goal-distance", "25"]


def _make_certificates(folder):
    """A CA, and one certificate it signs for 127.0.0.1 that the scheduler, the worker and the client share."""
    x509 = pytest.importorskip("cryptography.x509")
    from cryptography.hazmat.primitives import hashes, serialization
    from cryptography.hazmat.primitives.asymmetric import ec
    from cryptography.x509.oid import NameOID

    now = datetime.datetime.now(datetime.timezone.utc)

    def pem_key(key):
        return key.private_bytes(serialization.Encoding.PEM, serialization.PrivateFormat.PKCS8,
                                 serialization.NoEncryption())

    ca_key = ec.generate_private_key(ec.SECP256R1())
    ca_name = x509.Name([x509.NameAttribute(NameOID.COMMON_NAME, "odgpf-sumo test CA")])
    ca = (x509.CertificateBuilder().subject_name(ca_name).issuer_name(ca_name).public_key(ca_key.public_key())
          .serial_number(x509.random_serial_number()).not_valid_before(now - datetime.timedelta(minutes=5))
          .not_valid_after(now + datetime.timedelta(days=1))
          .add_extension(x509.BasicConstraints(ca=True, path_length=None), critical=True)
          .sign(ca_key, hashes.SHA256()))
    key = ec.generate_private_key(ec.SECP256R1())
    cert = (x509.CertificateBuilder()
            .subject_name(x509.Name([x509.NameAttribute(NameOID.COMMON_NAME, "127.0.0.1")]))
            .issuer_name(ca_name).public_key(key.public_key()).serial_number(x509.random_serial_number())
            .not_valid_before(now - datetime.timedelta(minutes=5)).not_valid_after(now + datetime.timedelta(days=1))
            .add_extension(x509.SubjectAlternativeName([x509.DNSName("localhost"),
                                                        x509.IPAddress(ipaddress.ip_address("127.0.0.1"))]),
                           critical=False)
            .add_extension(x509.BasicConstraints(ca=False, path_length=None), critical=True)
            .sign(ca_key, hashes.SHA256()))
    paths = {"ca": folder / "ca.pem", "cert": folder / "node.pem", "key": folder / "node-key.pem"}
    paths["ca"].write_bytes(ca.public_bytes(serialization.Encoding.PEM))
    paths["cert"].write_bytes(cert.public_bytes(serialization.Encoding.PEM))
    paths["key"].write_bytes(pem_key(key))
    return paths


def _security_yaml(path, ca, cert, key):
    path.write_text("distributed:\n  comm:\n    require-encryption: true\n    tls:\n"
                    f"      ca-file: {ca}\n      client:\n        cert: {cert}\n        key: {key}\n")
    return path


@pytest.mark.sumo
@pytest.mark.slow
def test_a_batch_runs_on_a_tls_cluster_with_a_security_file(tmp_path, capsys):
    distributed = pytest.importorskip("distributed")
    paths = _make_certificates(tmp_path)
    security = distributed.Security(tls_ca_file=str(paths["ca"]), tls_scheduler_cert=str(paths["cert"]),
                                    tls_scheduler_key=str(paths["key"]), tls_worker_cert=str(paths["cert"]),
                                    tls_worker_key=str(paths["key"]), tls_client_cert=str(paths["cert"]),
                                    tls_client_key=str(paths["key"]), require_encryption=True)
    yaml_file = _security_yaml(tmp_path / "dask-security.yaml", paths["ca"], paths["cert"], paths["key"])
    with distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=True, host="127.0.0.1",
                                  protocol="tls://", security=security, dashboard_address=None,
                                  silence_logs=40) as cluster:
        address = cluster.scheduler_address
        assert address.startswith("tls://")
        out = tmp_path / "out"
        assert main([str(NETWORK_DIR), *TLS_ARGS, "--scheduler", address, "--dask-security", str(yaml_file),
                     "--out", str(out)]) == 0
        with open(out / "runs.csv", newline="") as f:
            rows = list(csv.DictReader(f))
        assert [(r["run_id"], r["error"]) for r in rows] == [("s0-linear", "")]

        # the same from Dask's own config (distributed.comm.tls.*), without --dask-security
        import dask

        out3 = tmp_path / "out3"
        with dask.config.set({"distributed.comm.tls.ca-file": str(paths["ca"]),
                              "distributed.comm.tls.client.cert": str(paths["cert"]),
                              "distributed.comm.tls.client.key": str(paths["key"])}):
            assert main([str(NETWORK_DIR), *TLS_ARGS, "--scheduler", address, "--out", str(out3)]) == 0
        assert (out3 / "runs.csv").read_bytes() == (out / "runs.csv").read_bytes()

        # a client whose certificate another CA signed: the scheduler's TLS is mutual, one line, no stall
        other = tmp_path / "other"
        other.mkdir()
        foreign = _make_certificates(other)
        stranger = _security_yaml(tmp_path / "stranger.yaml", paths["ca"], foreign["cert"], foreign["key"])
        capsys.readouterr()  # what the batches above said (e.g. their collision warnings)
        started = time.monotonic()
        assert main([str(NETWORK_DIR), *TLS_ARGS, "--scheduler", address, "--dask-security", str(stranger),
                     "--out", str(tmp_path / "out2")]) == 2
        err = capsys.readouterr().err
        assert err.startswith("error: cannot reach the Dask scheduler") and err.count("\n") == 1, err
        assert time.monotonic() - started < 30
        assert not (tmp_path / "out2").exists()


def _bad_files(tmp_path):
    ca = tmp_path / "ca.pem"
    ca.write_text("-----BEGIN CERTIFICATE-----\n")
    cases = {
        "missing": (tmp_path / "no-such.yaml", "cannot read it"),
        "folder": (tmp_path, "cannot read it"),
        "not-yaml": ("distributed: [unclosed\n", "not YAML"),
        "latin-1": (b"distributed: \xe9\n", "cannot read it"),
        "list": ("- a\n- b\n", "not Dask's config format"),
        "empty": ("", "not Dask's config format"),
        "foreign-key": ("scheduler:\n  allowed-failures: 3\n", "not a distributed.comm.* key"),
        "wrong-type": ("distributed:\n  comm:\n    tls:\n      ca-file: 3\n", "must be a string"),
        "no-ca-file": ("distributed:\n  comm:\n    tls:\n      ca-file: nowhere.pem\n", "no such file"),
        "no-client": (f"distributed:\n  comm:\n    tls:\n      ca-file: {ca}\n", "needs Dask's TLS configuration"),
    }
    out = {}
    for name, (content, message) in cases.items():
        if isinstance(content, (str, bytes)):
            path = tmp_path / f"{name}.yaml"
            path.write_bytes(content if isinstance(content, bytes) else content.encode())
        else:
            path = content
        out[name] = (path, message)
    return out


@pytest.mark.parametrize("name", ["missing", "folder", "not-yaml", "latin-1", "list", "empty", "foreign-key",
                                  "wrong-type", "no-ca-file", "no-client"])
def test_a_bad_security_file_is_one_error_line(tmp_path, capsys, name):
    pytest.importorskip("distributed")
    path, message = _bad_files(tmp_path)[name]
    out = tmp_path / "out"
    assert main([str(NETWORK_DIR), *TLS_ARGS, "--scheduler", "tls://127.0.0.1:9", "--dask-security", str(path),
                 "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ") and err.count("\n") == 1 and message in err, err
    assert not out.exists()


@pytest.mark.parametrize("extra, message", [
    (["--dask-security", "x.yaml"], "--dask-security needs --batch"),
    (["--batch", "1", "--dask-security", "x.yaml"], "--dask-security needs --scheduler"),
])
def test_dask_security_needs_a_batch_on_a_scheduler(tmp_path, capsys, extra, message):
    out = tmp_path / "out"
    args = [a for a in TLS_ARGS if a not in ("--batch", "1")]
    assert main([str(NETWORK_DIR), *args, *extra, "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ") and err.count("\n") == 1 and message in err, err
    assert not out.exists()


def test_dask_security_with_a_tcp_scheduler_is_refused(tmp_path, capsys):
    pytest.importorskip("distributed")
    path = _security_yaml(tmp_path / "s.yaml", "a", "b", "c")
    out = tmp_path / "out"
    assert main([str(NETWORK_DIR), *TLS_ARGS, "--scheduler", "tcp://127.0.0.1:9", "--dask-security", str(path),
                 "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ") and err.count("\n") == 1 and "needs a tls:// scheduler" in err, err
    assert not out.exists()

"""Headless Chromium, offline, for the course's browser checks (the book, the lecturer's kit).

A request that is not a file goes to a closed port and fails, so a page that needs the network shows it (a
console error, a failed request in the performance log). Needs Debian's ``chromium`` and ``chromium-driver``
and selenium; :data:`MISSING` says which is absent (the tests skip on it).
"""
import shutil
from pathlib import Path

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
CHROMEDRIVER = shutil.which("chromedriver") or ("/usr/bin/chromedriver" if Path("/usr/bin/chromedriver").exists()
                                                 else None)
MISSING = None if (CHROMIUM and CHROMEDRIVER) else (
    "headless Chromium check needs Debian's chromium and chromium-driver "
    "(apt-get install chromium chromium-driver); not found on PATH")


def offline_driver(profile, *, window="1280,1600", performance=False):
    """A selenium Chrome driver, headless and offline, with the browser log (and the network events, with
    ``performance``) kept; ``profile`` is its user-data folder. The caller quits it."""
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    options = webdriver.ChromeOptions()
    options.binary_location = CHROMIUM
    for flag in ["--headless", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync",
                 f"--user-data-dir={profile}", f"--window-size={window}",
                 "--proxy-server=http://127.0.0.1:9", "--proxy-bypass-list=<-loopback>"]:
        options.add_argument(flag)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL", **({"performance": "ALL"} if performance else {})})
    driver = webdriver.Chrome(service=Service(CHROMEDRIVER), options=options)
    driver.set_script_timeout(120)
    return driver

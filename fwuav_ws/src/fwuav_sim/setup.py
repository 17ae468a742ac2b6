from glob import glob

from setuptools import find_packages, setup

package_name = "fwuav_sim"

setup(
    name=package_name,
    version="0.1.0",
    packages=find_packages(exclude=["test"]),
    data_files=[
        ("share/ament_index/resource_index/packages", ["resource/" + package_name]),
        ("share/" + package_name, ["package.xml"]),
        ("share/" + package_name + "/scenarios", glob("scenarios/*.yaml")),
        ("share/" + package_name + "/scenarios/family", glob("scenarios/family/*.yaml")),
        ("share/" + package_name + "/scenarios/wind", glob("scenarios/wind/*.yaml")),
        ("share/" + package_name + "/config", glob("config/*.yaml")),  # one params file per node
        ("share/" + package_name + "/launch", glob("launch/*.launch.xml")),  # ros2 launch fwuav_sim ...
    ],
    package_data={package_name: ["config/*.json"]},
    include_package_data=True,
    install_requires=["setuptools"],
    zip_safe=False,
    maintainer="fwuav developers",
    maintainer_email="fwuav@example.com",
    description="Flight model and simulator of a Monarch-like flapping-wing UAV.",
    license="BSD-3-Clause",
    tests_require=["pytest"],
    entry_points={"console_scripts": [
        "sim_node = fwuav_sim.ros.sim_node:main",
        "record_node = fwuav_sim.ros.record_node:main",
        "replay_node = fwuav_sim.ros.replay_node:main",
        "estimator_node = fwuav_sim.ros.estimator_node:main",
    ]},
)
